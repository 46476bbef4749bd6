# The actuator bridge process: DDS (hgv_node, bench/node) <-> CAN (hgv_can_bridge).
add_executable(hil_dds_bridge bridge_main.cc bridge_node.cc)
target_link_libraries(hil_dds_bridge PRIVATE hgv_node hgv_can_bridge hgv_can_app_common hgv_config hgv_units
                                             hgv_warnings)
