# Config: the one strict YAML reader and every loader on it (the scenario, its bench: section,
# the CAN mapping and the servo emulator's section). No DDS, CAN I/O or threads. The CAN data
# types come from hgv_can_protocol / hgv_servo_emulator_core; the cannelloni spec check from
# hgv_can_cannelloni.
add_library(hgv_config
  src/yaml_reader.cc
  src/document_text.cc
  src/fault_reader.cc
  src/scenario_config.cc
  src/bench_config.cc
  src/bench_config_document.cc
  src/can_mapping_loader.cc
  src/emulator_config_loader.cc
  src/loop_params.cc
  src/can_mapping_document.cc
  src/run_plan.cc
  src/can_placement.cc
  src/host_placement.cc)
target_include_directories(hgv_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hgv_config PUBLIC hgv_plant hgv_controller hgv_actuator_model hgv_loop
                                        hgv_can_protocol hgv_servo_emulator_core yaml-cpp
                                 PRIVATE hgv_can_cannelloni hgv_warnings)
# The default of bench.dds.security_keys: the keys the build makes (bench/dds, hgv_security_keys).
target_compile_definitions(hgv_config PRIVATE HGV_SECURITY_KEYS_DIR="${PROJECT_BINARY_DIR}/security")
