# The launcher of the distributed bench and the loader of the scenario's bench: section.
add_library(hgv_bench_dds_config bench_config.cc)
target_include_directories(hgv_bench_dds_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# realtime_config.h and the latency run merge live in bench/latency.
target_link_libraries(hgv_bench_dds_config PUBLIC hgv_bench_config hgv_latency_run
                                           PRIVATE hgv_can_cannelloni hgv_actuator_model hgv_warnings)

add_executable(hil_launcher
  launcher_main.cc
  session.cc
  recorder.cc
  fault_commander.cc
  child_process.cc
  summary_extras.cc
  can_setup.cc
  uml_guest.cc)
target_link_libraries(hil_launcher PRIVATE hgv_bench_dds_config hgv_mil hgv_dds_node
                                           hgv_servo_emulator_core hgv_latency_run hgv_warnings)
set(HGV_BRIDGE_EXE "")
if(TARGET hil_dds_bridge)
  set(HGV_BRIDGE_EXE $<TARGET_FILE:hil_dds_bridge>)
endif()
set(HGV_EMULATOR_EXE "")
if(TARGET hgv_servo_emulator)
  set(HGV_EMULATOR_EXE $<TARGET_FILE:hgv_servo_emulator>)
endif()
target_compile_definitions(hil_launcher PRIVATE
  HGV_PLANT_NODE_EXE="$<TARGET_FILE:hil_plant_node>"
  HGV_CONTROLLER_NODE_EXE="$<TARGET_FILE:hil_controller_node>"
  HGV_DDS_BRIDGE_EXE="${HGV_BRIDGE_EXE}"
  HGV_SERVO_EMULATOR_EXE="${HGV_EMULATOR_EXE}"
  HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>"
  HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
