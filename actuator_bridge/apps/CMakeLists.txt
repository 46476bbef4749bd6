# The CAN-side programs: hgv_servo_emulator, hgv_can_bridge_probe and hgv_can_gateway. Each main
# is an options struct and an app class (in their own files); what both print or need is in hgv_can_app_common.

# The reject-reason counters as JSON, shared by both programs (stop signals: hgv_realtime).
add_library(hgv_can_app_common counters_json.cc)
target_include_directories(hgv_can_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_can_app_common PUBLIC hgv_can_protocol hgv_can_bridge hgv_realtime
                                                nlohmann_json::nlohmann_json
                                         PRIVATE hgv_warnings)

# hgv_realtime (bench/realtime, std only): process set-up and the servo hops of the latency log.
add_executable(hgv_servo_emulator
  servo_emulator_main.cc
  servo_emulator_options.cc
  servo_emulator_app.cc
  emulator_latency.cc)
target_link_libraries(hgv_servo_emulator PRIVATE hgv_servo_emulator_core hgv_can_bus_factory
  hgv_can_app_common hgv_actuator_model hgv_config hgv_realtime hgv_units hgv_cmdline
  hgv_warnings)

add_executable(hgv_can_bridge_probe
  bridge_probe_main.cc
  bridge_probe_options.cc
  bridge_probe.cc
  bridge_probe_report.cc)
target_link_libraries(hgv_can_bridge_probe PRIVATE hgv_can_bridge hgv_can_bus_factory
  hgv_can_app_common hgv_actuator_model hgv_config hgv_units hgv_cmdline hgv_warnings)

# The CAN <-> UDP (cannelloni format) gateway: its forwarding core is a library for the tests.
find_package(Threads REQUIRED)
add_library(hgv_can_gateway_core can_gateway.cc)
target_include_directories(hgv_can_gateway_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_can_gateway_core PUBLIC hgv_can_bus Threads::Threads
                                           PRIVATE hgv_warnings)

add_executable(hgv_can_gateway
  can_gateway_main.cc
  can_gateway_options.cc
  can_gateway_app.cc)
target_link_libraries(hgv_can_gateway PRIVATE hgv_can_gateway_core hgv_can_bus_factory
  hgv_can_cannelloni hgv_config hgv_realtime nlohmann_json::nlohmann_json hgv_cmdline
  hgv_warnings)

# The conformance checker (./bench/hil check-actuator): its core is a library for the unit tests.
add_library(hgv_actuator_check_core actuator_check.cc actuator_check_steps.cc
  actuator_check_report.cc)
target_include_directories(hgv_actuator_check_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_actuator_check_core PUBLIC hgv_can_bridge hgv_actuator_model
                                              PRIVATE hgv_units hgv_warnings)
add_executable(hgv_actuator_check actuator_check_main.cc actuator_check_app.cc)
target_link_libraries(hgv_actuator_check PRIVATE hgv_actuator_check_core hgv_can_bus_factory
  hgv_config hgv_units hgv_cmdline hgv_warnings)
