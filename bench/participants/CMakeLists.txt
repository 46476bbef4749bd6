# The bench's DDS participants: thin processes doing messaging and scheduling around the pure
# loop core's steppers (bench/loop, the model-in-the-loop runner's code). QoS comes from
# config/qos/*.xml by profile name.
add_executable(hil_plant_node plant/plant_main.cc plant/plant_node.cc plant/plant_realtime.cc)
target_link_libraries(hil_plant_node PRIVATE hgv_node hgv_warnings)

add_executable(hil_controller_node controller/controller_main.cc controller/controller_node.cc)
target_link_libraries(hil_controller_node PRIVATE hgv_node hgv_warnings)
