# tests/fuzz: libFuzzer targets (BORENAV_FUZZ=ON, clang only; preset `fuzz`).
# Every source of the project is built with -fsanitize=fuzzer-no-link,
# address,undefined (the top-level CMakeLists.txt); each target links
# -fsanitize=fuzzer.  `.ci/run` (phase fuzz) runs each for a bounded time on
# a copy of its corpus tests/fuzz/corpus/<target>/ and fails on a crash.
# Run one by hand: build/fuzz/tests/fuzz/fuzz_ln200_log -max_total_time=60
#                  tests/fuzz/corpus/fuzz_ln200_log
function(bn_fuzz_target name src)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  target_link_libraries(${name} PRIVATE bn_host)
  target_compile_options(${name} PRIVATE ${BN_CXX_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

bn_fuzz_target(fuzz_ln200_log fuzz_ln200_log.cpp)
bn_fuzz_target(fuzz_table_io fuzz_table_io.cpp)
bn_fuzz_target(fuzz_scenario fuzz_keyvalue.cpp BN_FUZZ_READER=0)
bn_fuzz_target(fuzz_imu_spec fuzz_keyvalue.cpp BN_FUZZ_READER=1)
bn_fuzz_target(fuzz_calib_file fuzz_keyvalue.cpp BN_FUZZ_READER=2)
bn_fuzz_target(fuzz_mech_step fuzz_core.cpp BN_FUZZ_CORE=0)
bn_fuzz_target(fuzz_nav_step fuzz_core.cpp BN_FUZZ_CORE=1)
