# The bench's link emulator: a user-space delaying Ethernet link for netns hosts (this kernel has
# no sch_netem). The delay line is pure (no clock, no device) and unit-tested; the app makes the
# TAP pairs and forwards.
add_library(hgv_link
  src/delay_line.cc
  src/link_spec.cc
  src/tap_device.cc
  src/link_emulator.cc)
target_include_directories(hgv_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_link PUBLIC hgv_realtime nlohmann_json::nlohmann_json
                               PRIVATE hgv_warnings)

add_executable(hgv_link_emulator link_emulator_main.cc)
target_link_libraries(hgv_link_emulator PRIVATE hgv_link hgv_cmdline hgv_warnings)
