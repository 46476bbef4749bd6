find_package(GTest REQUIRED)
include(GoogleTest)

# hgv_add_test(<name> LABEL <unit|integration|vcan> SOURCES ... LIBS ...)
function(hgv_add_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hgv_units GTest::gtest GTest::gtest_main
                                        hgv_warnings)
  # Shared helpers: #include "support/files.h", "support/launcher_harness.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area plant controller actuator can cannelloni config loop realtime mil report dds launcher tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
