# Pure math: Eigen and the standard library only.

# hgv/units.h (pi, degrees) and hgv/name_table.h (enum <-> word tables): header only, used by
# every layer.
add_library(hgv_units INTERFACE)
target_include_directories(hgv_units INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/units/include)

add_library(hgv_plant
  src/vehicle_params.cc
  src/atmosphere.cc
  src/aerodynamics.cc
  src/hgv_model.cc
  src/measurement.cc
  src/ziggurat_normal.cc)
target_include_directories(hgv_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_plant PUBLIC hgv_units Eigen3::Eigen PRIVATE hgv_warnings)
