# The closed loop once: plant and controller steps, the run record and its metrics (eq. (44)).
# Pure: the plant, controller and actuator libraries, Eigen and std; no I/O.
add_library(hgv_loop src/run_metrics.cc)
target_include_directories(hgv_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_loop PUBLIC Eigen3::Eigen PRIVATE hgv_warnings)
