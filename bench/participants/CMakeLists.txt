# The bench's DDS participants: thin processes doing messaging and scheduling around the pure
# plant and controller libraries. QoS comes from config/qos/*.xml by profile name.
add_executable(hil_plant_node plant/plant_main.cc plant/plant_node.cc plant/plant_realtime.cc)
target_link_libraries(hil_plant_node PRIVATE hgv_node hgv_plant hgv_actuator_model hgv_warnings)

add_executable(hil_controller_node controller/controller_main.cc controller/controller_node.cc)
target_link_libraries(hil_controller_node PRIVATE hgv_node hgv_controller hgv_warnings)
hgv_use_pch(hil_plant_node dds)
hgv_use_pch(hil_controller_node dds)
