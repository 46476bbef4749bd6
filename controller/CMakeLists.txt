# Pure math: Eigen, the standard library and the plant's nominal model only.
add_library(hgv_controller
  src/gains.cc
  src/reference_generator.cc
  src/fixed_time_observer.cc
  src/fixed_time_differentiator.cc
  src/nominal_model.cc
  src/terminal_sliding_mode.cc
  src/ftc_controller.cc)
target_include_directories(hgv_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_controller PUBLIC hgv_plant hgv_units Eigen3::Eigen PRIVATE hgv_warnings)
