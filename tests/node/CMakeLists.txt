# The participant skeleton (bench/node) exists only with DDS.
if(NOT TARGET hgv_node)
  return()
endif()
hgv_add_test(node_endpoints_test LABEL unit
  SOURCES node_endpoints_test.cc
  LIBS hgv_node)
