# The launcher of the distributed bench and the loader of the scenario's bench: section.
add_library(hgv_bench_dds_config bench_config.cc)
target_include_directories(hgv_bench_dds_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgv_bench_dds_config PUBLIC hgv_bench_config PRIVATE hgv_warnings)
