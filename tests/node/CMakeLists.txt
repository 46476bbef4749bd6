hgv_add_test(node_endpoints_test LABEL unit
  SOURCES node_endpoints_test.cc
  LIBS hgv_node)
