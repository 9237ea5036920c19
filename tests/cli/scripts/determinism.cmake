# determinism.cmake: a command given the same input and options twice must
cmake_minimum_required(VERSION 3.25)  # policies of 3.25 (@VAR@ is not expanded in strings)
# write byte-identical output, and the same again when the input comes on
# stdin ('-') instead of from the file.
#   cmake -DCMD=exe "-DARGS=a|@IN@|b" [-DIN=file] -DDIR=dir -DNAME=n
#         [-DMIN_BYTES=n] [-DOTHER_ARGS=a|b] -P determinism.cmake
# ARGS: the arguments, '|'-separated; @IN@ stands for the input (IN, or '-'
# with IN on stdin).  The output is the command's stdout.  OTHER_ARGS, when
# given, are arguments that must give a DIFFERENT output (another seed):
# the check could fail.
if(NOT DEFINED MIN_BYTES)
  set(MIN_BYTES 1000)
endif()
function(bn_run tag arglist in_file)
  set(out ${DIR}/${NAME}_${tag}.out)
  string(REPLACE "|" ";" args "${arglist}")
  if(in_file)
    string(REPLACE "@IN@" "-" args "${args}")
    execute_process(COMMAND ${CMD} ${args} INPUT_FILE ${in_file} OUTPUT_FILE ${out}
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
  else()
    if(DEFINED IN)
      string(REPLACE "@IN@" "${IN}" args "${args}")
    endif()
    execute_process(COMMAND ${CMD} ${args} INPUT_FILE /dev/null OUTPUT_FILE ${out}
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${tag} run failed (${rc}): ${err}")
  endif()
  file(SIZE ${out} size)
  if(size LESS MIN_BYTES)
    message(FATAL_ERROR "${tag} output suspiciously short (${size} bytes)")
  endif()
  set(bn_size ${size} PARENT_SCOPE)
endfunction()
function(bn_same a b what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/${NAME}_${a}.out
                  ${DIR}/${NAME}_${b}.out RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${NAME}: ${what}: outputs differ")
  endif()
  message(STATUS "${NAME}: ${what}: byte-identical")
endfunction()

bn_run(run1 "${ARGS}" "")
bn_run(run2 "${ARGS}" "")
bn_same(run1 run2 "two runs")
if(DEFINED IN)
  bn_run(stdin "${ARGS}" "${IN}")
  bn_same(run1 stdin "file and stdin")
endif()
if(DEFINED OTHER_ARGS)
  bn_run(other "${OTHER_ARGS}" "")
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/${NAME}_run1.out
                  ${DIR}/${NAME}_other.out RESULT_VARIABLE diff)
  if(diff EQUAL 0)
    message(FATAL_ERROR "${NAME}: other options gave the same output: the check cannot fail")
  endif()
  message(STATUS "${NAME}: other options give another output, as they must")
endif()
message(STATUS "${NAME}: ${bn_size} bytes")
