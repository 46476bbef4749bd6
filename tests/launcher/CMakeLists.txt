# Tests of the distributed bench through its launcher. `integration`: DDS on the host, no CAN
# needed. `vcan`: the whole bench over DDS and a real vcan (inside user-mode Linux where the host
# has none).
if(NOT TARGET hil_launcher)
  return()
endif()
# Building the launcher builds every participant it starts.
set(HGV_LAUNCHER_TEST_DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HGV_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work"
  HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>"
  HGV_SERVO_EMULATOR_EXE="$<TARGET_FILE:hgv_servo_emulator>")

# The clock offsets' arithmetic (four timestamps), no network.
hgv_add_test(clock_offset_test LABEL unit
  SOURCES clock_offset_test.cc
  LIBS hgv_launcher)

# The launcher's fault commander against an in-process stand-in bridge.
hgv_add_test(fault_commander_test LABEL integration TIMEOUT 120
  SOURCES fault_commander_test.cc
  LIBS hgv_launcher DEFS ${HGV_LAUNCHER_TEST_DEFS})

foreach(t launcher_host_test launcher_can_host_test launcher_persistent_servo_test
          launcher_vcan_test realtime_run_test launcher_multihost_test
          launcher_start_retry_test)
  if(t STREQUAL launcher_vcan_test)
    set(label vcan)
  elseif(t STREQUAL launcher_multihost_test)
    set(label multihost)
  else()
    set(label integration)
  endif()
  hgv_add_test(${t} LABEL ${label} TIMEOUT 600
    SOURCES ${t}.cc
    LIBS hgv_report DEFS ${HGV_LAUNCHER_TEST_DEFS} DEPENDS hil_launcher)
endforeach()

# DDS-Security through the launcher: the keys the build makes (bench/dds, hgv_security_keys); the
# multihost test also runs the bench secured.
# Serial: the secured runs' authentication handshakes are CPU-heavy; beside the user-mode-Linux
# tests on 2 cores they should not also compete with each other.
if(TARGET hgv_security_keys)
  hgv_add_test(launcher_security_test LABEL integration TIMEOUT 600 SERIAL
    SOURCES launcher_security_test.cc
    LIBS hgv_report hgv_dds
    DEFS ${HGV_LAUNCHER_TEST_DEFS} HGV_SECURITY_KEYS_DIR="${HGV_SECURITY_KEYS_DIR}"
    DEPENDS hil_launcher hgv_security_keys)
endif()

# Integrity without security: rogue participants (no security) on the bench's domain. Serial: the
# plant-path test's rogue is named "bridge", which another test's bench on the same domain holds.
hgv_add_test(launcher_integrity_test LABEL integration TIMEOUT 600 SERIAL
  SOURCES launcher_integrity_test.cc
  LIBS hgv_report hgv_dds
  DEFS ${HGV_LAUNCHER_TEST_DEFS} DEPENDS hil_launcher)
