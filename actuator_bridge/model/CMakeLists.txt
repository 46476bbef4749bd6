# Pure math: Eigen and the standard library only.
add_library(hgv_actuator_model
  src/command_fault_injector.cc
  src/fault_profile.cc
  src/servo_model.cc)
target_include_directories(hgv_actuator_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_actuator_model PUBLIC hgv_units Eigen3::Eigen PRIVATE hgv_warnings)
