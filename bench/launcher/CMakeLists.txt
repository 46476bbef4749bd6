# The launcher of the distributed bench: a library (process set, supervision, recorder, fault
# commander, CAN set-up, user-mode-Linux guests, the split placement's network namespace) and a thin main.
add_library(hgv_launcher
  src/session.cc
  src/participant_commands.cc
  src/recorder.cc
  src/supervisor.cc
  src/fault_injection.cc
  src/session_report.cc
  src/fault_commander.cc
  src/child_process.cc
  src/bench_summary.cc
  src/uml_guest.cc
  src/can_guest.cc
  src/guest_boot.cc
  src/run_namespace.cc
  src/host_can.cc
  src/host_network.cc
  src/link_emulator_process.cc
  src/clock_offset.cc
  src/launcher_app.cc)
target_include_directories(hgv_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hgv_launcher PUBLIC hgv_config hgv_report hgv_dds hgv_node hgv_can_protocol
                                          hgv_can_bus_factory hgv_link
                                   PRIVATE hgv_servo_emulator_core hgv_warnings)
set(HGV_BRIDGE_EXE "")
if(TARGET hil_dds_bridge)
  set(HGV_BRIDGE_EXE $<TARGET_FILE:hil_dds_bridge>)
endif()
set(HGV_GATEWAY_EXE "")
if(TARGET hgv_can_gateway)
  set(HGV_GATEWAY_EXE $<TARGET_FILE:hgv_can_gateway>)
endif()
set(HGV_EMULATOR_EXE "")
if(TARGET hgv_servo_emulator)
  set(HGV_EMULATOR_EXE $<TARGET_FILE:hgv_servo_emulator>)
endif()
target_compile_definitions(hgv_launcher PRIVATE
  HGV_PLANT_NODE_EXE="$<TARGET_FILE:hil_plant_node>"
  HGV_CONTROLLER_NODE_EXE="$<TARGET_FILE:hil_controller_node>"
  HGV_DDS_BRIDGE_EXE="${HGV_BRIDGE_EXE}"
  HGV_SERVO_EMULATOR_EXE="${HGV_EMULATOR_EXE}"
  HGV_GATEWAY_EXE="${HGV_GATEWAY_EXE}"
  HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>"
  HGV_LINK_EMULATOR_EXE="$<TARGET_FILE:hgv_link_emulator>"
  HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hil_launcher launcher_main.cc)
target_link_libraries(hil_launcher PRIVATE hgv_launcher hgv_cmdline hgv_warnings)
# The launcher starts these: building it builds them (./bench/hil run builds only this).
add_dependencies(hil_launcher hil_plant_node hil_controller_node hgv_link_emulator)
if(TARGET hil_dds_bridge)
  add_dependencies(hil_launcher hil_dds_bridge hgv_servo_emulator hgv_can_gateway)
endif()
# bench.dds.security: on needs the build's keys.
if(TARGET hgv_security_keys)
  add_dependencies(hil_launcher hgv_security_keys)
endif()
