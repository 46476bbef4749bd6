# vcan integration tests (label vcan). Each runs through vcan_run.sh, which uses the host's vcan0
# where there is one, and otherwise boots Debian's user-mode Linux kernel with vcan (see
# shared/notes/vcan-anywhere.md); the output says which.
add_executable(can_socketcan_vcan_test socketcan_vcan_test.cc)
target_link_libraries(can_socketcan_vcan_test PRIVATE hgv_can_bus GTest::gtest GTest::gtest_main
  hgv_warnings)

set(VCAN_RUN ${CMAKE_CURRENT_SOURCE_DIR}/vcan_run.sh)
set(VCAN_PY /usr/bin/python3)
set(VCAN_ARGS --emulator $<TARGET_FILE:hgv_servo_emulator> --probe $<TARGET_FILE:hgv_can_bridge_probe>
  --source-dir ${HGV_REPO_ROOT})

add_test(NAME vcan_socketcan_bus
  COMMAND ${VCAN_RUN} --timeout 60 $<TARGET_FILE:can_socketcan_vcan_test>)
foreach(scenario servo_loop tools faults)
  add_test(NAME vcan_${scenario}
    COMMAND ${VCAN_RUN} --timeout 150 ${VCAN_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scenario_${scenario}.py
            ${VCAN_ARGS})
endforeach()
# On a host with vcan they share vcan0/vcan1, so one at a time; each guest has its own, and the
# rest of the suite (the launcher's guests included) may run beside them: a lock, not RUN_SERIAL.
set_tests_properties(vcan_socketcan_bus vcan_servo_loop vcan_tools vcan_faults PROPERTIES
  LABELS vcan TIMEOUT 240 RESOURCE_LOCK hgv_vcan_pair)

# ./bench/hil check-actuator on vcan0: the built-in emulator and a python-can actuator pass; the
# actuator made wrong (CRC polynomial, no heartbeat, sign) fails the check that names it.
add_test(NAME vcan_check_actuator
  COMMAND ${VCAN_RUN} --timeout 400 ${VCAN_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scenario_check_actuator.py
          ${VCAN_ARGS} --checker $<TARGET_FILE:hgv_actuator_check>)
set_tests_properties(vcan_check_actuator PROPERTIES LABELS vcan TIMEOUT 500 RESOURCE_LOCK hgv_vcan_pair)

# The split placement's UDP link (hgv_can_gateway in its own guest, in a network namespace of the
# test's own) under netem delay and loss: it boots its guest itself, so it needs no lock.
add_test(NAME vcan_split_link
  COMMAND ${VCAN_PY} ${CMAKE_CURRENT_SOURCE_DIR}/scenario_split_link.py ${VCAN_ARGS})
set_tests_properties(vcan_split_link PROPERTIES LABELS vcan TIMEOUT 240 SKIP_RETURN_CODE 77)
