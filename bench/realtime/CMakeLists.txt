# Real-time loop utilities and latency statistics (no DDS, no CAN): used by every participant.
add_library(hgv_realtime
  src/clock.cc
  src/periodic_scheduler.cc
  src/process_setup.cc
  src/latency_histogram.cc
  src/latency_events.cc
  src/latency_log.cc
  src/latency_recorder.cc
  src/latency_report.cc)
target_include_directories(hgv_realtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_realtime PUBLIC nlohmann_json::nlohmann_json PRIVATE hgv_warnings)

# Merges the per-process latency logs of a run into latency.json (+ histogram dump) and prints
# the summary table.
add_executable(hgv_latency_report apps/latency_report_main.cc)
target_link_libraries(hgv_latency_report PRIVATE hgv_realtime CLI11::CLI11 hgv_warnings)

# The scheduler alone at a given rate: wake-up lateness and misses on this host.
add_executable(hgv_rt_loop_probe apps/loop_probe_main.cc)
target_link_libraries(hgv_rt_loop_probe PRIVATE hgv_realtime CLI11::CLI11 hgv_warnings)

# CAN ping-pong on any CanBus backend (the latency benchmark's bare CAN hop), and its CLI over
# cannelloni/UDP or SocketCAN.
if(TARGET hgv_can_bus)
  add_library(hgv_can_ping src/can_ping.cc)
  target_link_libraries(hgv_can_ping PUBLIC hgv_realtime hgv_can_bus PRIVATE hgv_warnings)
endif()
if(TARGET hgv_can_cannelloni)
  add_executable(hgv_cannelloni_ping apps/cannelloni_ping_main.cc)
  target_link_libraries(hgv_cannelloni_ping PRIVATE hgv_can_ping hgv_can_cannelloni CLI11::CLI11
                                                    hgv_warnings)
endif()

if(HGV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(hgv_realtime_microbench apps/realtime_microbench.cc)
  target_link_libraries(hgv_realtime_microbench PRIVATE hgv_realtime benchmark::benchmark
                                                        hgv_warnings)
endif()
