hgv_add_test(run_metrics_test LABEL unit
  SOURCES run_metrics_test.cc
  LIBS hgv_loop)
