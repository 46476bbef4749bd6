find_package(GTest REQUIRED)
# Test files are small and each has its own helpers: no unity build here (names would clash).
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

# hgv_add_test(<name> LABEL <unit|integration|vcan> [SERIAL] [TIMEOUT s] SOURCES ... LIBS ...)
# SERIAL: ctest runs its tests alone (nothing else in parallel).
function(hgv_add_test name)
  cmake_parse_arguments(T "SERIAL" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hgv_units GTest::gtest GTest::gtest_main
                                        hgv_warnings)
  # Shared helpers: #include "support/files.h", "support/launcher_harness.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(HGV_PCH)
    target_precompile_headers(${name} REUSE_FROM hgv_test_pch)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                       RUN_SERIAL ${T_SERIAL} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
endfunction()

foreach(area plant controller actuator can cannelloni cmdline config loop realtime link mil report dds node launcher tools layers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
