# Model-in-the-loop: the whole loop in one process, single runs and Monte Carlo; and the loop
# core's parameters from a scenario (loop_params.h), which the participants and recorder use too.
add_library(hgv_mil src/closed_loop.cc src/loop_params.cc src/monte_carlo.cc)
target_include_directories(hgv_mil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_mil PUBLIC hgv_config hgv_loop PRIVATE hgv_warnings)
