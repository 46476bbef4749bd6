hgv_add_test(run_metrics_test LABEL unit
  SOURCES run_metrics_test.cc
  LIBS hgv_loop)
hgv_add_test(loop_steppers_test LABEL unit
  SOURCES plant_stepper_test.cc controller_stepper_test.cc run_record_test.cc
  LIBS hgv_loop)
# Its own executable: it replaces the global operator new to count allocations.
hgv_add_test(loop_allocation_test LABEL unit OWN_EXECUTABLE
  SOURCES loop_allocation_test.cc ../support/allocation_counter.cc
  LIBS hgv_loop)
