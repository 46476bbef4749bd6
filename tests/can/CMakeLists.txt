# CAN side of actuator_bridge: unit tests (label unit) and vcan integration tests (label vcan).
get_filename_component(HGV_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

hgv_add_test(can_crc8_test LABEL unit SOURCES crc8_test.cc LIBS hgv_can_protocol)
hgv_add_test(can_e2e_test LABEL unit SOURCES e2e_test.cc LIBS hgv_can_protocol)
hgv_add_test(can_codec_test LABEL unit SOURCES codec_test.cc LIBS hgv_can_protocol)
hgv_add_test(can_bus_test LABEL unit SOURCES bus_test.cc LIBS hgv_can_bus)
hgv_add_test(can_config_test LABEL unit SOURCES config_test.cc LIBS hgv_config
  DEFS HGV_SOURCE_DIR="${HGV_REPO_ROOT}")
hgv_add_test(can_dbc_test LABEL unit SOURCES dbc_test.cc LIBS hgv_can_protocol
  DEFS HGV_SOURCE_DIR="${HGV_REPO_ROOT}")
hgv_add_test(can_bridge_test LABEL unit SOURCES bridge_test.cc
  LIBS hgv_can_bridge hgv_servo_emulator_core)
hgv_add_test(can_emulator_test LABEL unit SOURCES emulator_test.cc
  LIBS hgv_can_bridge hgv_servo_emulator_core)
hgv_add_test(can_run_start_test LABEL unit SOURCES run_start_test.cc
  LIBS hgv_can_bridge hgv_servo_emulator_core)
hgv_add_test(can_actuator_check_test LABEL unit SOURCES actuator_check_test.cc
  LIBS hgv_actuator_check_core hgv_servo_emulator_core)
hgv_add_test(can_model_monitor_test LABEL unit SOURCES model_monitor_test.cc
  LIBS hgv_can_bridge hgv_servo_emulator_core)
hgv_add_test(can_servo_side_test LABEL unit SOURCES servo_side_test.cc
  LIBS hgv_servo_emulator_core)

# Every statement of the README's timeout/fail-safe and servo-side tables names a test that exists.
add_test(NAME can_readme_statements_tested
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_tests_check.py ${HGV_REPO_ROOT})
set_tests_properties(can_readme_statements_tested PROPERTIES LABELS unit)

hgv_add_test(can_gateway_test LABEL unit SOURCES gateway_test.cc LIBS hgv_can_gateway_core)

add_subdirectory(vcan)
