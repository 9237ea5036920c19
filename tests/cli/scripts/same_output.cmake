# same_output.cmake: the replay of a log read from a file and from stdin
# ('-') must be byte-identical.
#   cmake -DCMD=exe -DLOG=file -DARGS="a|b" -DDIR=dir -P same_output.cmake
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CMD} replay ${LOG} ${args} OUTPUT_FILE ${DIR}/from_file.csv
                RESULT_VARIABLE rc1)
execute_process(COMMAND ${CMD} replay - ${args} INPUT_FILE ${LOG}
                OUTPUT_FILE ${DIR}/from_stdin.csv RESULT_VARIABLE rc2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "replay failed: exit ${rc1} (file), ${rc2} (stdin)")
endif()
file(SIZE ${DIR}/from_file.csv size)
if(size LESS 1000)
  message(FATAL_ERROR "output suspiciously short (${size} bytes)")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/from_file.csv
                ${DIR}/from_stdin.csv RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "file and stdin replays differ")
endif()
message(STATUS "file and stdin replays are byte-identical (${size} bytes)")
