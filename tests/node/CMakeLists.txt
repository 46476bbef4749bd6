# The participant skeleton (bench/node) exists only with DDS.
if(NOT TARGET hgv_node)
  return()
endif()
hgv_add_test(node_endpoints_test LABEL unit
  SOURCES node_endpoints_test.cc
  LIBS hgv_node)

# Its own executable: the allocation counter replaces operator new.
hgv_add_test(node_heartbeat_allocation_test LABEL integration TIMEOUT 60 OWN_EXECUTABLE
  SOURCES heartbeat_allocation_test.cc ../support/allocation_counter.cc
  LIBS hgv_node
  DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
