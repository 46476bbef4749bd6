hgv_add_test(cannelloni_codec_test LABEL unit
  SOURCES cannelloni_codec_test.cc
  LIBS hgv_can_cannelloni)

# Real UDP sockets on 127.0.0.1 (no AF_CAN needed).
hgv_add_test(cannelloni_bus_test LABEL integration
  SOURCES cannelloni_bus_test.cc udp_peer.h
  LIBS hgv_can_cannelloni)

hgv_add_test(candump_log_test LABEL unit
  SOURCES candump_log_test.cc
  LIBS hgv_can_cannelloni)

hgv_add_test(cannelloni_spec_test LABEL unit
  SOURCES cannelloni_spec_test.cc
  LIBS hgv_can_cannelloni)

# The backend chosen by config: loader, factory, peer link, bridge <-> emulated servos over UDP.
hgv_add_test(cannelloni_backend_test LABEL integration
  SOURCES cannelloni_backend_test.cc
  LIBS hgv_can_bridge hgv_servo_emulator_core hgv_can_cannelloni hgv_config
  DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hgv_can_gateway's core with a real cannelloni end on 127.0.0.1.
hgv_add_test(cannelloni_gateway_test LABEL integration
  SOURCES gateway_udp_test.cc udp_peer.h
  LIBS hgv_can_gateway_core hgv_can_cannelloni)
