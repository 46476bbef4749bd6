# The bench's command lines (issue 9): CLI11 behind a plain interface, compiled once here instead
# of once per program. CLI11 is this library's private business; its users see std only.
find_package(CLI11 CONFIG REQUIRED)
add_library(hgv_cmdline src/app.cc)
target_include_directories(hgv_cmdline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_cmdline PRIVATE CLI11::CLI11 hgv_warnings)
