# Pure actuator model (Eigen/std only), shared by the model-in-the-loop runner and the servo emulator.
add_subdirectory(model)

# The CAN side (Linux SocketCAN). Its YAML loaders live in bench/config (hgv_config). See
# README.md for the protocol.
find_package(nlohmann_json 3 REQUIRED)

set(HGV_CAN_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Bus interface: SocketCAN, in-memory, bit-rate emulation.
add_library(hgv_can_bus
  src/bus/can_bus.cc
  src/bus/socketcan_bus.cc
  src/bus/can_netlink.cc
  src/bus/memory_bus.cc
  src/bus/bitrate_bus.cc)
target_include_directories(hgv_can_bus PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_bus PRIVATE hgv_warnings)

# Protocol: CRC, E2E, codec, reject reasons, mapping config (data types; no YAML).
add_library(hgv_can_protocol
  src/protocol/crc8.cc
  src/protocol/e2e.cc
  src/protocol/reject_reason.cc
  src/protocol/servo_codec.cc
  src/protocol/can_mapping.cc
  src/protocol/servo_message_map.cc)
target_include_directories(hgv_can_protocol PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_protocol PUBLIC hgv_can_bus
                                       PRIVATE hgv_actuator_model hgv_units hgv_warnings)

# The bus a mapping's bus: section names (SocketCAN, cannelloni, bit-rate emulation, candump log),
# for every process on the CAN side: bridge, servo emulator, launcher, latency bench.
add_library(hgv_can_bus_factory src/factory/bus_factory.cc)
target_include_directories(hgv_can_bus_factory PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_bus_factory PUBLIC hgv_can_protocol hgv_can_bus
                                          PRIVATE hgv_can_cannelloni hgv_warnings)

# The bridge's CAN half (used by the DDS bridge process). Its users make its bus with the factory.
add_library(hgv_can_bridge
  src/bridge/servo_bridge.cc
  src/bridge/bus_off_check.cc
  src/bridge/run_start.cc
  src/bridge/model_monitor.cc
  src/bridge/bridge_counters.cc)
target_include_directories(hgv_can_bridge PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_can_bridge PUBLIC hgv_can_protocol hgv_can_bus hgv_can_bus_factory
                                            hgv_actuator_model
                                     PRIVATE hgv_units hgv_warnings)

# Emulated servos: protocol + the shared actuator model (the bridge stands beside it, not below).
add_library(hgv_servo_emulator_core
  src/emulator/emulator_config.cc
  src/emulator/servo_emulator.cc)
target_include_directories(hgv_servo_emulator_core PUBLIC ${HGV_CAN_INCLUDE})
target_link_libraries(hgv_servo_emulator_core
  PUBLIC hgv_can_protocol hgv_actuator_model PRIVATE hgv_units hgv_warnings)

add_subdirectory(apps)

# CAN over UDP (cannelloni wire format), a backend for hosts without SocketCAN (issue 5).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cannelloni/CMakeLists.txt)
  add_subdirectory(cannelloni)
endif()

# The DDS side of the bridge (issue 4): the bridge process, DDS <-> CAN.
if(HGV_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds_bridge/CMakeLists.txt)
  add_subdirectory(dds_bridge)
endif()
