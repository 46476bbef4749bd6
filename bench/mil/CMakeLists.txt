# Model-in-the-loop: the whole loop in one process, single runs and Monte Carlo.
add_library(hgv_mil src/closed_loop.cc src/monte_carlo.cc)
target_include_directories(hgv_mil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_mil PUBLIC hgv_config hgv_loop PRIVATE hgv_warnings)
