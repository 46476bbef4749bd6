# Real-time loop utilities and latency statistics (std + nlohmann_json; no DDS, no CAN): the
# scheduler, process set-up, the latency log and its statistics, a participant's figures file.
add_library(hgv_realtime
  src/atomic_file.cc
  src/clock.cc
  src/periodic_scheduler.cc
  src/process_setup.cc
  src/latency_histogram.cc
  src/latency_events.cc
  src/latency_log.cc
  src/latency_recorder.cc
  src/latency_report.cc
  src/rt_stats.cc
  src/stop_signal.cc
  src/host_load.cc)
target_include_directories(hgv_realtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_realtime PUBLIC nlohmann_json::nlohmann_json PRIVATE hgv_warnings)
