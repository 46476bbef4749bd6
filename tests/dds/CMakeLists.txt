# The DDS transport layer (bench/dds) and the participant skeleton (bench/node).
if(NOT TARGET hgv_dds)
  return()
endif()
hgv_add_test(dds_pubsub_test LABEL integration TIMEOUT 120
  SOURCES dds_pubsub_test.cc
  LIBS hgv_node
  DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HGV_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")

hgv_add_test(fault_messages_test LABEL unit
  SOURCES fault_messages_test.cc
  LIBS hgv_dds)

# Integrity without security: writer grants, name binding, drop counts, sample checks. Its own
# executable: the allocation counter replaces operator new.
hgv_add_test(writer_guard_test LABEL unit OWN_EXECUTABLE
  SOURCES writer_guard_test.cc ../support/allocation_counter.cc
  LIBS hgv_dds)

hgv_add_test(dds_integrity_test LABEL integration TIMEOUT 120
  SOURCES dds_integrity_test.cc
  LIBS hgv_dds
  DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
