# DDS transport of the bench: RAII participant with XML QoS profiles, typed readers and writers,
# topic names, fault messages. Knows no scenario and no process lifecycle.
add_library(hgv_dds
  src/participant.cc
  src/topics.cc
  src/fault_messages.cc)
target_include_directories(hgv_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_dds PUBLIC hgv_dds_types hgv_actuator_model Eigen3::Eigen
                              PRIVATE hgv_warnings)

