# sim_same.cmake: `borenav simulate` is deterministic, and a preset printed
# with --print-scenario and run as a file gives the same log, truth and depth.
#   cmake -DSIM=borenav -DDIR=dir -P sim_same.cmake
foreach(run a b)
  execute_process(COMMAND ${SIM} simulate --preset well -o ${DIR}/same_${run}.log
                          --truth ${DIR}/same_${run}.csv --depth ${DIR}/same_${run}_depth.csv
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND ${SIM} simulate --preset well --print-scenario
                OUTPUT_FILE ${DIR}/same_well.scn RESULT_VARIABLE rc)
execute_process(COMMAND ${SIM} simulate ${DIR}/same_well.scn -o ${DIR}/same_c.log
                        --truth ${DIR}/same_c.csv --depth ${DIR}/same_c_depth.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate of the printed scenario failed (${rc})")
endif()
foreach(ext .csv _depth.csv)
  foreach(run b c)
    file(SHA256 ${DIR}/same_a${ext} ha)
    file(SHA256 ${DIR}/same_${run}${ext} hb)
    if(NOT ha STREQUAL hb)
      message(FATAL_ERROR "same_a${ext} and same_${run}${ext} differ")
    endif()
  endforeach()
endforeach()
# the logs differ only in the header line naming the scenario
foreach(run b c)
  file(STRINGS ${DIR}/same_a.log la REGEX "^[^#]")
  file(STRINGS ${DIR}/same_${run}.log lb REGEX "^[^#]")
  if(NOT la STREQUAL lb)
    message(FATAL_ERROR "same_a.log and same_${run}.log differ")
  endif()
endforeach()
message(STATUS "deterministic: identical outputs")
