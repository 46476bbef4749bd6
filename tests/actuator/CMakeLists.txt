hgv_add_test(actuator_model_test LABEL unit
  SOURCES command_fault_injector_test.cc fault_profile_test.cc servo_model_test.cc
  LIBS hgv_actuator_model)
