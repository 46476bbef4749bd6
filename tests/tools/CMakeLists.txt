# The latency benchmark's arithmetic (bench/tools/latency).
hgv_add_test(latency_figures_test LABEL unit
  SOURCES latency_figures_test.cc
  LIBS hgv_latency_figures)

# The bare CAN ping-pong over cannelloni (UDP on 127.0.0.1).
hgv_add_test(cannelloni_ping_test LABEL integration
  SOURCES cannelloni_ping_test.cc
  LIBS hgv_can_cannelloni hgv_can_ping)

# The bare DDS ping-pong with the bench's QoS file (two participants, one process).
if(TARGET hgv_dds_ping)
  hgv_add_test(dds_ping_test LABEL integration
    SOURCES dds_ping_test.cc
    LIBS hgv_dds_ping
    DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HGV_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
         HGV_SECURITY_KEYS_DIR="${HGV_SECURITY_KEYS_DIR}"
    DEPENDS hgv_security_keys)
endif()

# hil_cli sim as a script runs it: exit codes and the divergence line.
hgv_add_test(hil_cli_test LABEL integration
  SOURCES hil_cli_test.cc
  DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HGV_CLI="$<TARGET_FILE:hil_cli>"
  DEPENDS hil_cli)
