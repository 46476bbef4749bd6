set(HGV_CONFIG_TEST_DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                         HGV_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")

hgv_add_test(scenario_config_test LABEL unit
  SOURCES scenario_config_test.cc scenario_bounds_test.cc
  LIBS hgv_config DEFS ${HGV_CONFIG_TEST_DEFS})

hgv_add_test(bench_config_test LABEL unit
  SOURCES bench_config_test.cc host_placement_test.cc
  LIBS hgv_config DEFS ${HGV_CONFIG_TEST_DEFS})

hgv_add_test(yaml_reader_test LABEL unit
  SOURCES yaml_reader_test.cc
  LIBS hgv_config)

hgv_add_test(run_plan_test LABEL unit
  SOURCES run_plan_test.cc
  LIBS hgv_config hgv_mil DEFS ${HGV_CONFIG_TEST_DEFS})
