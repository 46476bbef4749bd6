hgv_add_test(periodic_scheduler_test LABEL unit
  SOURCES periodic_scheduler_test.cc
  LIBS hgv_realtime)

hgv_add_test(latency_histogram_test LABEL unit
  SOURCES latency_histogram_test.cc
  LIBS hgv_realtime)

hgv_add_test(latency_recorder_test LABEL unit
  SOURCES latency_recorder_test.cc latency_log_test.cc latency_report_test.cc
  LIBS hgv_realtime)
target_compile_definitions(latency_recorder_test PRIVATE
  HGV_LATENCY_SCRIPT="${PROJECT_SOURCE_DIR}/bench/realtime/scripts/latency_log.py")

hgv_add_test(process_setup_test LABEL unit
  SOURCES process_setup_test.cc
  LIBS hgv_realtime)

# Counts heap allocations (global operator new replaced in this binary only).
hgv_add_test(realtime_alloc_test LABEL unit
  SOURCES alloc_test.cc
  LIBS hgv_realtime)

# The run-folder tools end to end: hgv_latency_report merges logs into latency.json and the
# histogram dump, scripts/latency_log.py draws the PNG from either.
hgv_add_test(latency_tools_test LABEL integration
  SOURCES latency_tools_test.cc
  LIBS hgv_realtime)
target_compile_definitions(latency_tools_test PRIVATE
  HGV_LATENCY_SCRIPT="${PROJECT_SOURCE_DIR}/bench/realtime/scripts/latency_log.py"
  HGV_LATENCY_REPORT="$<TARGET_FILE:hgv_latency_report>")
add_dependencies(latency_tools_test hgv_latency_report)

# Real clock, ~0.2 s: a slowed cycle is always counted (no bound on the machine's speed).
hgv_add_test(slowed_loop_test LABEL integration
  SOURCES slowed_loop_test.cc
  LIBS hgv_realtime)

# The latency benchmark's arithmetic (bench/latency).
if(TARGET hgv_latency_figures)
  hgv_add_test(latency_figures_test LABEL unit
    SOURCES latency_figures_test.cc
    LIBS hgv_latency_figures)
endif()

# The bare DDS ping-pong with the bench's QoS file (two participants, one process).
if(TARGET hgv_dds_ping)
  hgv_add_test(dds_ping_test LABEL integration
    SOURCES dds_ping_test.cc
    LIBS hgv_dds_ping)
  target_compile_definitions(dds_ping_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The launcher's merge of a run's latency logs, on hand-made logs.
if(TARGET hgv_latency_run)
  hgv_add_test(run_latency_test LABEL unit
    SOURCES run_latency_test.cc
    LIBS hgv_latency_run)
endif()

# Short real-time runs of the whole bench through the launcher (cannelloni on 127.0.0.1, a few
# seconds of real time each): deadline counts consistent with cycles, a slowed controller in its
# hop. Label integration; no timing thresholds.
if(TARGET hil_launcher)
  hgv_add_test(realtime_run_test LABEL integration TIMEOUT 600
    SOURCES realtime_run_test.cc
    LIBS hgv_latency_run hgv_bench_config)
  target_compile_definitions(realtime_run_test PRIVATE
    HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>")
  add_dependencies(realtime_run_test hil_launcher hil_plant_node hil_controller_node)
  if(TARGET hil_dds_bridge)
    add_dependencies(realtime_run_test hil_dds_bridge hgv_servo_emulator)
  endif()
endif()
