# tests/firmware (host side): the generator of the embedded log and the host
# twin of the Cortex-M4F example (the cross build itself is the separate
# project tests/firmware/CMakeLists.txt, run by .ci/run's firmware phase).
add_executable(gen_fw_log ${CMAKE_CURRENT_LIST_DIR}/gen_fw_log.cpp)
target_compile_options(gen_fw_log PRIVATE ${BN_CXX_WARNINGS})

add_executable(fw_host ${CMAKE_CURRENT_LIST_DIR}/fw_host.c ${CMAKE_CURRENT_LIST_DIR}/fw_run.c
                       ${CMAKE_CURRENT_LIST_DIR}/fw_fmt.c)
target_include_directories(fw_host PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(fw_host PRIVATE borenav::borenav)
# strtok_r: POSIX, host only
target_compile_definitions(fw_host PRIVATE _POSIX_C_SOURCE=200809L)
set_target_properties(fw_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(fw_host PRIVATE ${BN_C_WARNINGS})

# the committed log is what the generator makes
add_test(NAME firmware.log_regen
  COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:gen_fw_log>
          -DREF=${CMAKE_CURRENT_LIST_DIR}/fw_log.h -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fw_log.h
          -P ${CMAKE_CURRENT_LIST_DIR}/scripts/regen_check.cmake)
# the example's computation on the host: no internal failure, end attitude
# against the closed-form truth
add_test(NAME firmware.host_truth COMMAND fw_host --truth)
set_tests_properties(firmware.log_regen firmware.host_truth PROPERTIES LABELS unit)
