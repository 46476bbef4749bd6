# Config: the scenario file and its bench: section, strictly read. No DDS, CAN I/O or threads.
add_library(hgv_config
  src/yaml_reader.cc
  src/scenario_config.cc
  src/bench_config.cc
  src/loop_params.cc)
target_include_directories(hgv_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_config PUBLIC hgv_plant hgv_controller hgv_actuator_model hgv_loop yaml-cpp
                                 PRIVATE hgv_can_cannelloni hgv_warnings)
