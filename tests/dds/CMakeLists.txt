# Tests of the distributed bench (issue 4). `integration`: DDS on the host, no CAN needed.
# `vcan`: the whole bench over DDS and a real vcan (inside user-mode Linux where the host has none).
if(NOT TARGET hil_launcher)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
set(HGV_DDS_TEST_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

hgv_add_test(dds_pubsub_test LABEL integration TIMEOUT 120
  SOURCES dds_pubsub_test.cc
  LIBS hgv_dds_node)
target_compile_definitions(dds_pubsub_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   HGV_TEST_WORK_DIR="${HGV_DDS_TEST_WORK}")

hgv_add_test(fault_messages_test LABEL unit
  SOURCES fault_messages_test.cc
  LIBS hgv_dds_node)

# The launcher's fault commander, compiled in (it is part of the launcher executable).
hgv_add_test(fault_commander_test LABEL integration TIMEOUT 120
  SOURCES fault_commander_test.cc ${PROJECT_SOURCE_DIR}/bench/launcher/fault_commander.cc
  LIBS hgv_dds_node nlohmann_json::nlohmann_json)
target_include_directories(fault_commander_test PRIVATE ${PROJECT_SOURCE_DIR}/bench/launcher)
target_compile_definitions(fault_commander_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hgv_add_test(bench_config_test LABEL unit
  SOURCES bench_config_test.cc
  LIBS hgv_bench_dds_config)
target_compile_definitions(bench_config_test PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     HGV_TEST_WORK_DIR="${HGV_DDS_TEST_WORK}")

foreach(t launcher_host_test launcher_can_host_test launcher_vcan_test)
  if(t STREQUAL launcher_vcan_test)
    set(label vcan)
  else()
    set(label integration)
  endif()
  hgv_add_test(${t} LABEL ${label} TIMEOUT 600
    SOURCES ${t}.cc
    LIBS hgv_mil nlohmann_json::nlohmann_json)
  target_compile_definitions(${t} PRIVATE HGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          HGV_TEST_WORK_DIR="${HGV_DDS_TEST_WORK}"
                                          HGV_LAUNCHER_EXE="$<TARGET_FILE:hil_launcher>")
  # The launcher starts these: they must be built before the test runs.
  add_dependencies(${t} hil_launcher hil_plant_node hil_controller_node)
  if(TARGET hil_dds_bridge)
    add_dependencies(${t} hil_dds_bridge hgv_servo_emulator)
  endif()
endforeach()
