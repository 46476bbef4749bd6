hgv_add_test(closed_loop_test LABEL integration
  SOURCES closed_loop_test.cc
  LIBS hgv_mil DEFS HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
