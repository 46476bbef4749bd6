# The bench's DDS participants: thin processes doing messaging and scheduling around the pure
# plant and controller libraries. QoS comes from config/qos/*.xml by profile name.
find_package(CLI11 REQUIRED)

# Shared by every participant (and the bridge and the launcher): RAII participant, writers and
# readers, heartbeat and bench control.
add_library(hgv_dds_node
  common/src/participant.cc
  common/src/topics.cc
  common/src/bench_node.cc
  common/src/fault_messages.cc)
target_include_directories(hgv_dds_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(hgv_dds_node PUBLIC hgv_dds_types hgv_actuator_model Eigen3::Eigen CLI11::CLI11
                                   PRIVATE hgv_warnings)

add_executable(hil_plant_node plant/plant_main.cc plant/plant_node.cc plant/plant_realtime.cc)
target_link_libraries(hil_plant_node PRIVATE hgv_dds_node hgv_bench_dds_config hgv_plant
                                             hgv_actuator_model hgv_latency_run hgv_warnings)

add_executable(hil_controller_node controller/controller_main.cc controller/controller_node.cc)
target_link_libraries(hil_controller_node PRIVATE hgv_dds_node hgv_bench_dds_config hgv_controller
                                                  hgv_latency_run hgv_warnings)
