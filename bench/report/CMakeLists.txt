# What a run writes: summary.json, histories, the sigma tables, the model-in-the-loop comparison,
# figures (the repository's Python scripts), latency.json, the run folder itself.
add_library(hgv_report
  src/summary_writer.cc
  src/history_writer.cc
  src/mil_comparison.cc
  src/run_latency.cc
  src/run_folder.cc
  src/repo_script.cc)
target_include_directories(hgv_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_report PUBLIC hgv_mil hgv_realtime nlohmann_json::nlohmann_json
                                 PRIVATE hgv_warnings)
target_compile_definitions(hgv_report PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
