hgv_add_test(controller_unit_test LABEL unit
  SOURCES
    gains_test.cc
    nominal_model_test.cc
    fixed_time_observer_test.cc
    fixed_time_differentiator_test.cc
    terminal_sliding_mode_test.cc
    reference_generator_test.cc
    ftc_controller_test.cc
  LIBS hgv_controller)

# Its own executable: it replaces the global operator new to count allocations.
hgv_add_test(controller_alloc_test LABEL unit OWN_EXECUTABLE
  SOURCES step_allocation_test.cc ../support/allocation_counter.cc
  LIBS hgv_controller)
