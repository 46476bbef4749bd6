hgv_add_test(scenario_config_test LABEL unit
  SOURCES scenario_config_test.cc
  LIBS hgv_bench_config)
target_compile_definitions(scenario_config_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hgv_add_test(run_metrics_test LABEL unit
  SOURCES run_metrics_test.cc
  LIBS hgv_mil)

hgv_add_test(closed_loop_test LABEL integration
  SOURCES closed_loop_test.cc
  LIBS hgv_mil)
target_compile_definitions(closed_loop_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
