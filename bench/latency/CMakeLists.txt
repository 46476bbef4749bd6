# The latency benchmark (./bench/hil bench latency): bare DDS ping-pong with the bench's QoS, bare
# CAN ping-pong on the bench's CAN backend, the bench's real-time loop, and their ratio.

add_library(hgv_latency_figures bench_figures.cc)
target_include_directories(hgv_latency_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_latency_figures PUBLIC nlohmann_json::nlohmann_json PRIVATE hgv_warnings)

# Real-time figures of a participant, the slow knob, and the launcher's merge of a run's latency
# logs into latency.json, the histogram dump and PNG (no DDS).
add_library(hgv_latency_run rt_stats.cc run_latency.cc participant_rt.cc)
target_include_directories(hgv_latency_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_latency_run PUBLIC hgv_realtime nlohmann_json::nlohmann_json
                                      PRIVATE hgv_warnings)

if(HGV_BUILD_DDS AND TARGET hgv_dds_node AND TARGET hil_launcher)
  add_library(hgv_dds_ping dds_ping.cc)
  target_include_directories(hgv_dds_ping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hgv_dds_ping PUBLIC hgv_dds_node hgv_realtime PRIVATE hgv_warnings)

  # Uses the launcher's child-process class as it is (compiled in, not edited).
  add_executable(hil_latency_bench latency_bench_main.cc
                                   ${PROJECT_SOURCE_DIR}/bench/launcher/child_process.cc)
  target_include_directories(hil_latency_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench/launcher)
  target_link_libraries(hil_latency_bench PRIVATE hgv_dds_ping hgv_latency_figures
                                                  hgv_bench_dds_config hgv_can_bridge
                                                  hgv_can_ping CLI11::CLI11 hgv_warnings)
  target_compile_definitions(hil_latency_bench PRIVATE
    HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>")
endif()
