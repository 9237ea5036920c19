# tty.cmake: the progress display appears when stderr is a terminal.  Runs
# the command under script(1) (util-linux), which gives it a pseudo-terminal,
# and checks the final progress line; prints SKIP when script is missing.
#   cmake -DCMD=borenav -DARGS="a|b" -DWANT_RE=regex [-DNOT_RE=regex] -P tty.cmake
find_program(SCRIPT script)
if(NOT SCRIPT)
  message(STATUS "SKIP: script(1) not found: no pseudo-terminal to test with")
  return()
endif()
string(REPLACE "|" " " line "${ARGS}")
execute_process(COMMAND ${SCRIPT} -qec "${CMD} ${line} > /dev/null" /dev/null
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "terminal output: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}")
endif()
if(DEFINED WANT_RE AND NOT "${out}" MATCHES "${WANT_RE}")
  message(FATAL_ERROR "the terminal output does not match '${WANT_RE}'")
endif()
if(DEFINED NOT_RE AND "${out}" MATCHES "${NOT_RE}")
  message(FATAL_ERROR "the terminal output matches '${NOT_RE}'")
endif()
