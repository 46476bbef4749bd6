# bench/: config loading, the model-in-the-loop runner, reports, the CLI and (with DDS) the launcher.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Scenario config (YAML), shared by the model-in-the-loop runner and the distributed bench.
add_library(hgv_bench_config
  src/config/yaml_reader.cc
  src/config/scenario_config.cc)
target_include_directories(hgv_bench_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hgv_bench_config PUBLIC hgv_plant hgv_controller hgv_actuator_model yaml-cpp
                                       PRIVATE hgv_warnings)

# Model-in-the-loop runner and its reports.
add_library(hgv_mil
  src/mil/closed_loop.cc
  src/mil/run_metrics.cc
  src/mil/monte_carlo.cc
  src/report/summary_writer.cc
  src/report/history_writer.cc)
target_include_directories(hgv_mil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                   PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hgv_mil PUBLIC hgv_bench_config nlohmann_json::nlohmann_json
                              PRIVATE hgv_warnings)

add_executable(hil_cli src/cli/main.cc src/cli/sim_command.cc src/cli/run_folder.cc)
target_include_directories(hil_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hil_cli PRIVATE hgv_mil CLI11::CLI11 hgv_warnings)
target_compile_definitions(hil_cli PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(HGV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(hil_benchmark src/benchmark/mil_benchmark.cc)
  target_link_libraries(hil_benchmark PRIVATE hgv_mil benchmark::benchmark hgv_warnings)
  target_compile_definitions(hil_benchmark PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Real-time scheduling and latency statistics (no DDS).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/realtime/CMakeLists.txt)
  add_subdirectory(realtime)
endif()

# The distributed bench (Fast DDS participants and their launcher).
foreach(part participants launcher)
  if(HGV_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The latency benchmark (after the launcher: it runs the bench's loop through it).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/latency/CMakeLists.txt)
  add_subdirectory(latency)
endif()
