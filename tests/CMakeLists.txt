find_package(GTest REQUIRED)
# The libraries' unity build is per target; test executables set their own (hgv_add_test).
set(CMAKE_UNITY_BUILD OFF)
# Build time (issue 9): the test files themselves are glue around the libraries under test, which
# keep the project's optimisation; optimising the glue (GoogleTest macros, nlohmann_json, <regex>)
# cost a third of the whole build. -DHGV_TEST_OPT=-O2 restores it.
set(HGV_TEST_OPT "-O0" CACHE STRING "Optimisation level of the test files (not of the libraries)")
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REGEX REPLACE "-O[0-3s]" "${HGV_TEST_OPT}" CMAKE_CXX_FLAGS_${config}
         "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
include(GoogleTest)

# One precompiled header for the whole suite (GoogleTest, Eigen, the standard library), compiled
# once and reused by every test target: most test files are one translation unit each, and
# parsing gtest.h and Eigen was most of their compile time.
add_library(hgv_test_pch OBJECT support/pch_anchor.cc)
target_link_libraries(hgv_test_pch PRIVATE GTest::gtest Eigen3::Eigen hgv_warnings)
if(HGV_PCH)
  target_precompile_headers(hgv_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Dense>
                            <nlohmann/json.hpp> <cmath> <cstdint> <chrono> <filesystem>
                            <fstream> <map> <random> <regex> <sstream> <string> <thread>
                            <vector>)
endif()

# hgv_add_test(<group> LABEL <unit|integration|vcan|...> [SERIAL] [TIMEOUT s] [OWN_EXECUTABLE]
#               SOURCES ... LIBS ... [DEFS ...] [DEPENDS target...])
# A group is a set of test sources sharing a label, a timeout and SERIAL (ctest runs its tests
# alone). Build time (issue 9): a folder's groups are compiled into one executable, <folder>_tests,
# as one unity translation unit: the test files share most of what they instantiate (GoogleTest's
# assertions, nlohmann_json, <regex>, the launcher harness), and eleven launcher test files cost
# 75 CPU-s as eleven translation units against 15 as one. Each group's tests are discovered in
# that executable through a filter on the suites its own sources define, so labels, timeouts and
# SERIAL stay per group. OWN_EXECUTABLE keeps a group apart (it replaces operator new, say).
function(hgv_add_test group)
  cmake_parse_arguments(T "SERIAL;OWN_EXECUTABLE" "LABEL;TIMEOUT" "SOURCES;LIBS;DEFS;DEPENDS"
                        ${ARGN})
  if(T_OWN_EXECUTABLE)
    set(exe ${group})
  else()
    get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    set(exe ${folder}_tests)
  endif()
  if(NOT TARGET ${exe})
    add_executable(${exe})
    target_link_libraries(${exe} PRIVATE hgv_units GTest::gtest GTest::gtest_main hgv_warnings)
    # Shared helpers: #include "support/files.h", "support/launcher_harness.h".
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    if(HGV_PCH)
      target_precompile_headers(${exe} REUSE_FROM hgv_test_pch)
    endif()
    if(HGV_UNITY)
      set_target_properties(${exe} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
  endif()
  target_sources(${exe} PRIVATE ${T_SOURCES})
  target_link_libraries(${exe} PRIVATE ${T_LIBS})
  if(T_DEFS)
    target_compile_definitions(${exe} PRIVATE ${T_DEFS})
  endif()
  if(T_DEPENDS)
    add_dependencies(${exe} ${T_DEPENDS})
  endif()

  # The suites this group's sources define (TEST, TEST_F, TEST_P at the start of a line).
  set(suites "")
  foreach(src ${T_SOURCES})
    if(src MATCHES "\\.cc$")
      get_filename_component(path ${src} ABSOLUTE)
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
      file(STRINGS ${path} lines REGEX "^TEST(_F|_P)?\\([A-Za-z0-9_]+")
      foreach(line IN LISTS lines)
        string(REGEX REPLACE "^TEST(_F|_P)?\\(([A-Za-z0-9_]+).*" "\\2" suite "${line}")
        list(APPEND suites ${suite})
      endforeach()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES suites)
  if(NOT suites)
    message(FATAL_ERROR "hgv_add_test(${group}): no TEST, TEST_F or TEST_P in ${T_SOURCES}")
  endif()
  # A suite in two groups of one executable would run twice, under two labels.
  get_property(taken TARGET ${exe} PROPERTY HGV_TEST_SUITES)
  foreach(suite ${suites})
    if(suite IN_LIST taken)
      message(FATAL_ERROR "hgv_add_test(${group}): suite ${suite} is already in another group "
                          "of ${exe}")
    endif()
  endforeach()
  set_property(TARGET ${exe} APPEND PROPERTY HGV_TEST_SUITES ${suites})
  # Plain and parameterised names: Suite.Test and Instance/Suite.Test/param.
  set(filter "")
  foreach(suite ${suites})
    string(APPEND filter "${suite}.*:*/${suite}.*:")
  endforeach()

  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${exe} TEST_FILTER ${filter}
                       PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} RUN_SERIAL ${T_SERIAL}
                       DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
endfunction()

foreach(area plant controller actuator can cannelloni cmdline config loop realtime link mil report dds node launcher tools layers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
