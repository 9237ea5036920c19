# monte_carlo.cmake: 5 seeds of the vibration test, simulated and replayed,
# then mc_nees with bounds (tests/cli/vibration.cmake says which and why).
set(pairs "")
foreach(s 1 2 3 4 5)
  execute_process(COMMAND ${BN} simulate ${SCN} --imu ln200 --seed ${s} --time-column
                          --conditions ${COND} -o ${DIR}/mc${s}.log --truth ${DIR}/mc${s}_truth.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate seed ${s} failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND ${BN} replay ${DIR}/mc${s}.log --time-column --rate 1 --lat 51.0794278
                          --lon -114.132858 --height 1106.6 --attitude 0.3,-0.2,97.675
                          --zupt auto --height-aid 1106.6 -o ${DIR}/mc${s}.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "replay seed ${s} failed (${rc}): ${err}")
  endif()
  list(APPEND pairs ${DIR}/mc${s}.csv ${DIR}/mc${s}_truth.csv)
endforeach()
set(ENV{BN_NEES_BOUNDS} "5.5 20 80")
execute_process(COMMAND ${NEES} 600 ${pairs} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "NEES beyond the bounds above")
endif()
