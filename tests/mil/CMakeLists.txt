hgv_add_test(closed_loop_test LABEL integration
  SOURCES closed_loop_test.cc
  LIBS hgv_mil)
target_compile_definitions(closed_loop_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
