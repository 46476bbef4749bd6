# DDS transport of the bench: RAII participant with XML QoS profiles, typed readers and writers,
# topic names, fault messages. Knows no scenario and no process lifecycle.
add_library(hgv_dds
  src/participant.cc
  src/topics.cc
  src/fault_messages.cc
  src/security.cc
  src/writer_guard.cc
  src/sample_checks.cc)
target_include_directories(hgv_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_dds PUBLIC hgv_dds_types hgv_actuator_model Eigen3::Eigen
                              nlohmann_json::nlohmann_json
                              PRIVATE hgv_warnings)


# DDS-Security keys (bench.dds.security: on): the bench CA, a certificate per participant and the
# signed governance and permissions, made in the build folder (never in the source tree).
find_program(HGV_OPENSSL openssl)
set(HGV_SECURITY_KEYS_DIR ${PROJECT_BINARY_DIR}/security CACHE INTERNAL "DDS-Security keys")
set(HGV_SECURITY_NAMES plant controller bridge launcher latency_ping latency_pong intruder)
set(HGV_SECURITY_CONFIG ${PROJECT_SOURCE_DIR}/config/security)
if(HGV_OPENSSL)
  add_custom_command(
    OUTPUT ${HGV_SECURITY_KEYS_DIR}/permissions.p7s ${HGV_SECURITY_KEYS_DIR}/participant_security.xml
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/security/make_security.sh ${HGV_SECURITY_KEYS_DIR}
            ${HGV_SECURITY_CONFIG} ${HGV_SECURITY_NAMES}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/security/make_security.sh
            ${HGV_SECURITY_CONFIG}/governance.xml ${HGV_SECURITY_CONFIG}/permissions.xml
            ${HGV_SECURITY_CONFIG}/participant_security.xml
    COMMENT "DDS-Security: bench CA, participant certificates, signed governance and permissions"
    VERBATIM)
  add_custom_target(hgv_security_keys ALL
    DEPENDS ${HGV_SECURITY_KEYS_DIR}/permissions.p7s ${HGV_SECURITY_KEYS_DIR}/participant_security.xml)
else()
  message(STATUS "openssl not found: no DDS-Security keys (bench.dds.security: on will fail)")
endif()
