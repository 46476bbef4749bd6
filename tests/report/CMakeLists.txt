# The launcher's merge of a run's latency logs, on hand-made logs.
hgv_add_test(run_latency_test LABEL unit
  SOURCES run_latency_test.cc
  LIBS hgv_report)
