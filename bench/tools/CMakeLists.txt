# The programs on top of the libraries: nothing below bench/tools uses anything in it.

# hil_cli: model-in-the-loop comparison (./bench/hil sim).
add_executable(hil_cli cli/main.cc cli/sim_command.cc)
target_link_libraries(hil_cli PRIVATE hgv_report hgv_cmdline hgv_warnings)

# Real-time probes and the latency report tool (no DDS, no CAN).
add_executable(hgv_latency_report realtime/latency_report_main.cc)
target_link_libraries(hgv_latency_report PRIVATE hgv_realtime hgv_cmdline hgv_warnings)
add_executable(hgv_rt_loop_probe realtime/loop_probe_main.cc)
target_link_libraries(hgv_rt_loop_probe PRIVATE hgv_realtime hgv_cmdline hgv_warnings)

# Bare CAN ping-pong on any CanBus backend (the latency benchmark's CAN hop) and its CLI.
add_library(hgv_can_ping latency/can_ping.cc)
target_include_directories(hgv_can_ping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/latency)
target_link_libraries(hgv_can_ping PUBLIC hgv_realtime hgv_can_bus PRIVATE hgv_warnings)
add_executable(hgv_cannelloni_ping latency/cannelloni_ping_main.cc)
target_link_libraries(hgv_cannelloni_ping PRIVATE hgv_can_ping hgv_can_cannelloni hgv_cmdline
                                                  hgv_warnings)

# The latency benchmark's arithmetic.
add_library(hgv_latency_figures latency/bench_figures.cc)
target_include_directories(hgv_latency_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/latency)
target_link_libraries(hgv_latency_figures PUBLIC nlohmann_json::nlohmann_json PRIVATE hgv_warnings)

if(HGV_BUILD_DDS)
  # Bare DDS ping-pong on the bench's QoS profiles.
  add_library(hgv_dds_ping latency/dds_ping.cc latency/dds_variants.cc)
  target_include_directories(hgv_dds_ping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/latency)
  target_link_libraries(hgv_dds_ping PUBLIC hgv_dds hgv_realtime PRIVATE hgv_warnings)

  # ./bench/hil bench latency: bare DDS, bare CAN and the bench's loop in one run.
  add_executable(hil_latency_bench latency/latency_bench_main.cc latency/latency_bench.cc
                                   latency/latency_bench_print.cc latency/bench_probes.cc)
  target_link_libraries(hil_latency_bench PRIVATE hgv_dds_ping hgv_latency_figures hgv_launcher
                                                  hgv_node
                                                  hgv_can_bridge hgv_can_ping hgv_cmdline
                                                  hgv_warnings)
  target_compile_definitions(hil_latency_bench PRIVATE
    HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>")
  add_dependencies(hil_latency_bench hil_launcher)
endif()

if(HGV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(hil_benchmark benchmark/mil_benchmark.cc)
  target_link_libraries(hil_benchmark PRIVATE hgv_mil benchmark::benchmark hgv_warnings)
  target_compile_definitions(hil_benchmark PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(hgv_realtime_microbench realtime/realtime_microbench.cc)
  target_link_libraries(hgv_realtime_microbench PRIVATE hgv_realtime benchmark::benchmark
                                                        hgv_warnings)
endif()
