# The closed loop once: plant and controller steps, the run record and its metrics (eq. (44)).
# Pure: the plant, controller and actuator libraries, Eigen and std; no config files, DDS, CAN,
# clocks.
add_library(hgv_loop src/controller_stepper.cc src/plant_stepper.cc src/run_metrics.cc
                     src/run_record.cc)
target_include_directories(hgv_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_loop PUBLIC Eigen3::Eigen hgv_plant hgv_controller hgv_actuator_model
                               PRIVATE hgv_units hgv_warnings)
