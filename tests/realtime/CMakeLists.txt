set(HGV_LATENCY_SCRIPT_DEF
  HGV_LATENCY_SCRIPT="${PROJECT_SOURCE_DIR}/bench/report/scripts/latency_log.py")

hgv_add_test(periodic_scheduler_test LABEL unit
  SOURCES periodic_scheduler_test.cc
  LIBS hgv_realtime)

hgv_add_test(latency_histogram_test LABEL unit
  SOURCES latency_histogram_test.cc
  LIBS hgv_realtime)

hgv_add_test(latency_recorder_test LABEL unit
  SOURCES latency_recorder_test.cc latency_log_test.cc latency_report_test.cc
  LIBS hgv_realtime DEFS ${HGV_LATENCY_SCRIPT_DEF})

hgv_add_test(process_setup_test LABEL unit
  SOURCES process_setup_test.cc
  LIBS hgv_realtime)

# Its own executable: it counts heap allocations (global operator new replaced in it only).
hgv_add_test(realtime_alloc_test LABEL unit OWN_EXECUTABLE
  SOURCES alloc_test.cc
  LIBS hgv_realtime)

# The run-folder tools end to end: hgv_latency_report merges logs into latency.json and the
# histogram dump, scripts/latency_log.py draws the PNG from either.
hgv_add_test(latency_tools_test LABEL integration
  SOURCES latency_tools_test.cc
  LIBS hgv_realtime
  DEFS ${HGV_LATENCY_SCRIPT_DEF} HGV_LATENCY_REPORT="$<TARGET_FILE:hgv_latency_report>"
  DEPENDS hgv_latency_report)

# Real clock, ~0.2 s: a slowed cycle is always counted (no bound on the machine's speed).
hgv_add_test(slowed_loop_test LABEL integration
  SOURCES slowed_loop_test.cc
  LIBS hgv_realtime)

hgv_add_test(atomic_file_test LABEL unit
  SOURCES atomic_file_test.cc
  LIBS hgv_realtime)
