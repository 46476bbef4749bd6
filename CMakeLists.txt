cmake_minimum_required(VERSION 3.22)
project(hgv_hil_bench LANGUAGES CXX C VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings apply to our own targets only (generated DDS code is compiled without them).
add_library(hgv_warnings INTERFACE)
target_compile_options(hgv_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Build time (issue 9): the libraries and programs build as unity translation units (their .cc
# files merged, so that Fast DDS, Eigen and nlohmann_json are parsed once per target instead of
# once per file); the test suite shares one precompiled header instead (tests/CMakeLists.txt).
# CLI11 is compiled once for all programs, in hgv_cmdline (bench/cmdline).
# -DHGV_UNITY=OFF / -DHGV_PCH=OFF build without them.
option(HGV_UNITY "Build libraries and programs as unity translation units" ON)
option(HGV_PCH "Use the test suite's precompiled header" ON)
set(CMAKE_UNITY_BUILD ${HGV_UNITY})
# Rebuilds after a branch switch or a clean build folder come from ccache where it is installed.
find_program(HGV_CCACHE ccache)
if(HGV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HGV_CCACHE})
endif()
# gold links the suite's fifty executables in half the time of the default ld.bfd (binutils ships
# both); -DHGV_LINKER=bfd goes back.
set(HGV_LINKER "gold" CACHE STRING "Linker for -fuse-ld= (bfd, gold, lld)")
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=${HGV_LINKER}" HGV_LINKER_WORKS)
if(HGV_LINKER_WORKS)
  add_link_options("-fuse-ld=${HGV_LINKER}")
endif()

# Sanitizer builds (issue 12), each in its own build folder (./bench/hil test --sanitize KIND):
# address = AddressSanitizer + UndefinedBehaviorSanitizer, thread = ThreadSanitizer. Any report
# fails the test that caused it (UBSan does not recover). -O1 keeps the suite's run time sane
# while the stack traces stay readable.
set(HGV_SANITIZE "" CACHE STRING "Sanitizer build: '' (none), address (ASan+UBSan) or thread")
set_property(CACHE HGV_SANITIZE PROPERTY STRINGS "" address thread)
if(HGV_SANITIZE STREQUAL "address")
  set(HGV_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
elseif(HGV_SANITIZE STREQUAL "thread")
  set(HGV_SANITIZE_FLAGS -fsanitize=thread)
elseif(NOT HGV_SANITIZE STREQUAL "")
  message(FATAL_ERROR "HGV_SANITIZE must be address, thread or empty, got '${HGV_SANITIZE}'")
endif()
if(HGV_SANITIZE_FLAGS)
  add_compile_options(${HGV_SANITIZE_FLAGS} -fno-omit-frame-pointer -g1)
  add_link_options(${HGV_SANITIZE_FLAGS})
  foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REGEX REPLACE "-O[0-3s]" "-O1" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
  endforeach()
endif()

option(HGV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HGV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HGV_BUILD_DDS "Build the Fast DDS participants" ON)

# Pure math libraries: Eigen and std only. Their link lines show it.
# actuator_bridge/model is the pure actuator model; the rest of actuator_bridge/ does CAN I/O.
add_subdirectory(plant)
add_subdirectory(controller)
# Topic types (and the DDS targets' precompiled header), before every target that uses them.
if(HGV_BUILD_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(actuator_bridge)

# Everything with I/O.
add_subdirectory(bench)

option(HGV_FUZZ "Build the libFuzzer targets (needs clang; ./bench/hil fuzz)" OFF)
if(HGV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets' replays are part of the suite; their libFuzzer builds need only the libraries.
if(HGV_BUILD_TESTS OR HGV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
