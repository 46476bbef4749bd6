# The actuator bridge process: DDS (hgv_dds_node, bench/participants) <-> CAN (hgv_can_bridge).
add_executable(hil_dds_bridge bridge_main.cc bridge_node.cc)
target_link_libraries(hil_dds_bridge PRIVATE hgv_dds_node hgv_bench_dds_config hgv_can_bridge
                                             hgv_warnings)
