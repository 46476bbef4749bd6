# Pure math: Eigen and the standard library only.
add_library(hgv_plant
  src/vehicle_params.cc
  src/atmosphere.cc
  src/aerodynamics.cc
  src/hgv_model.cc
  src/measurement.cc)
target_include_directories(hgv_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_plant PUBLIC Eigen3::Eigen PRIVATE hgv_warnings)
