# Fuzz targets (issue 12). Each target is one LLVMFuzzerTestOneInput over the code that reads
# untrusted bytes: cannelloni datagrams, servo frames through the E2E check and the codec, the
# config loaders, and the DDS samples the participants take. Two builds of each:
#  - fuzz_replay_<target>, with the normal compiler, linked with replay_main.cc: the suite
#    replays the seed corpus and every regression input (corpus/<target>/) on every build;
#  - fuzz_<target>, with clang's libFuzzer + ASan + UBSan, when configured with -DHGV_FUZZ=ON and
#    clang (./bench/hil fuzz TARGET [SECONDS] makes that build in build-fuzz/ and runs it).
set(HGV_FUZZ_TARGETS cannelloni_datagram servo_codec config_loaders)
set(fuzz_libs_cannelloni_datagram hgv_can_cannelloni)
set(fuzz_libs_servo_codec hgv_can_protocol)
set(fuzz_libs_config_loaders hgv_config)
# The participants' sample handling needs the topic types (a build with HGV_BUILD_DDS).
if(TARGET hgv_dds)
  list(APPEND HGV_FUZZ_TARGETS dds_samples)
  set(fuzz_libs_dds_samples hgv_dds)
endif()

foreach(target ${HGV_FUZZ_TARGETS})
  if(HGV_BUILD_TESTS)
    add_executable(fuzz_replay_${target} fuzz_${target}.cc replay_main.cc)
    target_link_libraries(fuzz_replay_${target} PRIVATE ${fuzz_libs_${target}} hgv_warnings)
    add_test(NAME FuzzReplay.${target}
             COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(FuzzReplay.${target} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  if(HGV_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}} hgv_warnings)
  endif()
endforeach()
