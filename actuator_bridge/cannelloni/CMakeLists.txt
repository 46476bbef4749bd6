# CAN over UDP in the cannelloni wire format: a CanBus backend for hosts without SocketCAN.
add_library(hgv_can_cannelloni
  src/cannelloni_codec.cc
  src/cannelloni_bus.cc
  src/candump_log_bus.cc
  src/cannelloni_spec.cc)
target_include_directories(hgv_can_cannelloni PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hgv_can_cannelloni PUBLIC hgv_can_bus PRIVATE hgv_warnings)
