# Tests: one executable per file, labelled by folder.
#   tests/unit/test_*.c|cpp      label unit      (closed-form and table oracles)
#   tests/accuracy/test_*.c|cpp  label accuracy  (long runs, physics oracles)
#   tests/<area>/*.cmake         explicit CLI / golden tests (labels cli, golden)
#   tests/bench/bench_*.c|cpp    benchmark programs: the `bench` target runs
#                                them; never part of ctest (no timed asserts)
# A test's main returns its failure count; tests/common/check.h prints every
# comparison it makes with the tolerance used.
add_library(bn_testlib INTERFACE)
target_include_directories(bn_testlib INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common
                           ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(bn_testlib INTERFACE borenav::borenav ${GeographicLib_LIBRARIES})

function(bn_add_test_dir dir label)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.c
                                   ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src IN LISTS srcs)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE bn_testlib)
    if(src MATCHES "\\.c$")
      set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                            C_EXTENSIONS OFF)
      target_compile_options(${name} PRIVATE ${BN_C_WARNINGS})
    else()
      target_compile_options(${name} PRIVATE ${BN_CXX_WARNINGS})
    endif()
    add_test(NAME ${label}.${name} COMMAND ${name})
    set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT 600)
  endforeach()
endfunction()

bn_add_test_dir(unit unit)
bn_add_test_dir(accuracy accuracy)

# Explicit tests of the CLI and golden files, one .cmake per area.
file(GLOB bn_test_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
list(SORT bn_test_cmake)
foreach(f IN LISTS bn_test_cmake)
  include(${f})
endforeach()

# Benchmarks: built with the tests, run by `cmake --build B --target bench`.
file(GLOB bn_bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.c
                                          ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
set(bn_bench_cmds COMMAND ${CMAKE_COMMAND} -E echo "borenav benchmarks (tests/bench)")
foreach(src IN LISTS bn_bench_srcs)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bn_testlib)
  list(APPEND bn_bench_cmds COMMAND ${name})
endforeach()
add_custom_target(bench ${bn_bench_cmds} USES_TERMINAL
                  COMMENT "running the benchmark programs of tests/bench")
