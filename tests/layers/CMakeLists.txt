# Every include between the libraries points down the layers of bench/README.md.
add_test(NAME layers_point_down
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers_point_down PROPERTIES LABELS unit TIMEOUT 60)

# No source file over 400 lines, no function over 80, no main over 60 (function extents from
# Universal Ctags, which ./bench/hil installs).
find_program(HGV_CTAGS ctags)
if(HGV_CTAGS)
  add_test(NAME sources_within_size_limits
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(sources_within_size_limits PROPERTIES LABELS unit TIMEOUT 120)
endif()
