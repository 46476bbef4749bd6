# Pure actuator model (Eigen/std only), shared by the model-in-the-loop runner and the servo emulator.
add_subdirectory(model)

# The CAN side (Linux SocketCAN). Its YAML loaders live in bench/config (hgv_config). See
# README.md for the protocol.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

set(HGV_CAN_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Bus interface: SocketCAN, in-memory, bit-rate emulation.
add_library(hgv_can_bus
  src/bus/can_bus.cc
  src/bus/socketcan_bus.cc
  src/bus/memory_bus.cc
  src/bus/bitrate_bus.cc)
target_include_directories(hgv_can_bus PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_bus PRIVATE hgv_warnings)

# Protocol: CRC, E2E, codec, mapping config (data types; no YAML).
add_library(hgv_can_protocol
  src/protocol/crc8.cc
  src/protocol/e2e.cc
  src/protocol/servo_codec.cc
  src/protocol/can_mapping.cc
  src/protocol/servo_message_map.cc)
target_include_directories(hgv_can_protocol PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_protocol PUBLIC hgv_can_bus
                                       PRIVATE hgv_actuator_model hgv_warnings)

# The bridge's CAN half (used by the DDS bridge process).
add_library(hgv_can_bridge
  src/bridge/servo_bridge.cc
  src/bridge/bridge_counters.cc
  src/bridge/bus_factory.cc)
target_include_directories(hgv_can_bridge PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_bridge PUBLIC hgv_can_protocol hgv_can_bus hgv_can_cannelloni
                                     PRIVATE hgv_warnings)

# Emulated servos: protocol + the shared actuator model.
add_library(hgv_servo_emulator_core
  src/emulator/emulator_config.cc
  src/emulator/servo_emulator.cc)
target_include_directories(hgv_servo_emulator_core PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_servo_emulator_core
  PUBLIC hgv_can_protocol hgv_can_bridge hgv_actuator_model PRIVATE hgv_warnings)

# hgv_realtime (bench/realtime, std only): process set-up and the servo hops of the latency log.
add_executable(hgv_servo_emulator apps/servo_emulator_main.cc apps/run_control.cc
                                  apps/emulator_latency.cc)
target_link_libraries(hgv_servo_emulator PRIVATE hgv_servo_emulator_core hgv_config hgv_realtime CLI11::CLI11
  nlohmann_json::nlohmann_json hgv_warnings)

add_executable(hgv_can_bridge_probe apps/bridge_probe_main.cc apps/run_control.cc)
target_link_libraries(hgv_can_bridge_probe PRIVATE hgv_can_bridge hgv_config CLI11::CLI11
  nlohmann_json::nlohmann_json hgv_warnings)

# CAN over UDP (cannelloni wire format), a backend for hosts without SocketCAN (issue 5).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cannelloni/CMakeLists.txt)
  add_subdirectory(cannelloni)
endif()

# The DDS side of the bridge (issue 4): the bridge process, DDS <-> CAN.
if(HGV_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds_bridge/CMakeLists.txt)
  add_subdirectory(dds_bridge)
endif()
