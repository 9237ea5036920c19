# expect.cmake: run one command and check its exit code and messages.
# (In scripts/ so that tests/CMakeLists.txt, which includes tests/*/*.cmake, does not.)
#   cmake -DCMD=exe -DARGS="a|b|c" [-DSTDIN=file] -DWANT_RC=n
#         [-DERR_RE=regex] [-DOUT_RE="re1|re2"] [-DOUT_EMPTY=1]
#         [-DNO_FILE=path] [-DPRE_CLEAN=path] -P expect.cmake
# ARGS and OUT_RE use '|' between items (a ';' would be split by add_test).
# ERR_RE must match stderr; every OUT_RE item must match stdout; NO_FILE
# must not exist afterwards (a failed run leaves no output behind).
string(REPLACE "|" ";" args "${ARGS}")
if(DEFINED PRE_CLEAN)
  file(REMOVE "${PRE_CLEAN}" "${PRE_CLEAN}.part")
endif()
if(DEFINED STDIN)
  execute_process(COMMAND ${CMD} ${args} INPUT_FILE "${STDIN}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${CMD} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
endif()
message(STATUS "command: ${CMD} ${args}")
message(STATUS "exit code: ${rc} (want ${WANT_RC})")
message(STATUS "stderr: ${err}")
set(fail "")
if(NOT rc STREQUAL "${WANT_RC}")
  string(APPEND fail "exit code ${rc}, want ${WANT_RC}; ")
endif()
if(DEFINED ERR_RE AND NOT err MATCHES "${ERR_RE}")
  string(APPEND fail "stderr does not match '${ERR_RE}'; ")
endif()
if(DEFINED OUT_RE)
  string(REPLACE "|" ";" res "${OUT_RE}")
  foreach(re IN LISTS res)
    if(NOT out MATCHES "${re}")
      string(APPEND fail "stdout does not match '${re}'; ")
    endif()
  endforeach()
endif()
if(OUT_EMPTY AND NOT out STREQUAL "")
  string(APPEND fail "stdout is not empty; ")
endif()
if(DEFINED NO_FILE AND (EXISTS "${NO_FILE}" OR EXISTS "${NO_FILE}.part"))
  string(APPEND fail "${NO_FILE} (or .part) exists after a failed run; ")
endif()
if(fail)
  message(FATAL_ERROR "${fail}")
endif()
