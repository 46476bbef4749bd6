# What a run writes: summary.json, histories, the sigma tables, figures, latency.json.
add_library(hgv_report
  src/summary_writer.cc
  src/history_writer.cc
  src/run_latency.cc)
target_include_directories(hgv_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_report PUBLIC hgv_mil hgv_realtime nlohmann_json::nlohmann_json
                                 PRIVATE hgv_warnings)
