# The participant skeleton shared by the plant, controller and bridge processes: heartbeat,
# bench_control, start handshake, stop signals, the common command line, real-time set-up.
add_library(hgv_node
  src/bench_node.cc
  src/node_endpoints.cc
  src/participant_rt.cc)
target_include_directories(hgv_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_node PUBLIC hgv_dds hgv_config hgv_realtime hgv_cmdline
                               PRIVATE hgv_warnings)
