# fault_run.cmake: simulate the tests/stream scenario with one board fault,
# replay it, and compare what the guard detected with what the simulator
# injected (its stderr counts), then bound the trajectory error; optionally
# replay again with the guard's action off (OFFARG) and require the error to
# be larger (the action's measured effect, docs/reliability.md).
#   BN ERR SCN DIR NAME IMU RPIMU SEED KIND(drop|spike|sat|stuck) TOL FA
#   BOUNDS (traj_error named bounds, e.g. max_h<=0.2|end_h<=0.1) [OFFARG OFFBOUNDS]
#   [SIMARGS, RPARGS: more simulate / replay options, '|'-separated] [CLEAN=1: nothing of KIND
#   injected, the test is of false alarms]
string(REPLACE "|" ";" bounds "${BOUNDS}")
set(site --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 0.3,-0.2,97.675
         --zupt auto --height-aid 1106.6 --time-column --increments --rate 400)
string(REPLACE "|" ";" simargs "${SIMARGS}")
string(REPLACE "|" ";" rpargs "${RPARGS}")
execute_process(COMMAND ${BN} simulate ${SCN} --imu ${IMU} --seed ${SEED} --time-column ${simargs}
                        -o ${DIR}/${NAME}.log --truth ${DIR}/${NAME}_truth.csv
                RESULT_VARIABLE rc ERROR_VARIABLE serr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc}): ${serr}")
endif()
message(STATUS "${serr}")
if(serr MATCHES "IMU model: ([0-9]+) sensor samples dropped, ([0-9]+) spikes, ([0-9]+) saturated, ([0-9]+) stuck episodes")
  set(inj_drop ${CMAKE_MATCH_1})
  set(inj_spike ${CMAKE_MATCH_2})
  set(inj_sat ${CMAKE_MATCH_3})
  set(inj_stuck ${CMAKE_MATCH_4})
elseif(CLEAN)  # simulate prints no counts when it injected nothing
  foreach(k drop spike sat stuck)
    set(inj_${k} 0)
  endforeach()
else()
  message(FATAL_ERROR "no fault counts from simulate")
endif()

function(replay out_var csv)
  execute_process(COMMAND ${BN} replay ${DIR}/${NAME}.log ${site} --imu ${RPIMU} ${rpargs} ${ARGN}
                          -o ${csv}
                  RESULT_VARIABLE rc ERROR_VARIABLE rerr)
  message(STATUS "${rerr}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "replay failed (${rc})")
  endif()
  set(${out_var} "${rerr}" PARENT_SCOPE)
endfunction()

replay(rerr ${DIR}/${NAME}.csv)
set(det_drop 0)
set(det_spike 0)
set(det_sat 0)
set(det_stuck 0)
if(rerr MATCHES "sensor stream: ([0-9]+) gaps \\(([0-9]+) samples lost[^)]*\\), ([0-9]+) spikes [a-z, ]+ \\(([0-9]+) suspects were level changes\\), ([0-9]+) samples saturated, ([0-9]+) stuck-channel episodes")
  set(det_drop ${CMAKE_MATCH_2})
  set(det_spike ${CMAKE_MATCH_3})
  set(det_sat ${CMAKE_MATCH_5})
  set(det_stuck ${CMAKE_MATCH_6})
endif()
set(fail "")
foreach(k drop spike sat stuck)
  math(EXPR d "${det_${k}} - ${inj_${k}}")
  if(d LESS 0)
    math(EXPR d "-(${d})")
  endif()
  if(k STREQUAL KIND)
    set(lim ${TOL})
  else()
    set(lim ${FA})
  endif()
  message(STATUS "${k}: injected ${inj_${k}}, detected ${det_${k}}, |difference| ${d} (allowed ${lim})")
  if(d GREATER lim)
    set(fail "${fail} ${k}")
  endif()
endforeach()
if(NOT CLEAN AND NOT inj_${KIND} GREATER 0)
  set(fail "${fail} (the simulator injected no ${KIND} fault)")
endif()
if(fail)
  message(FATAL_ERROR "detected counts off:${fail}")
endif()
execute_process(COMMAND ${ERR} ${DIR}/${NAME}.csv ${DIR}/${NAME}_truth.csv ${bounds}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "errors beyond the bounds above (guard on)")
endif()
if(OFFARG)
  string(REPLACE "|" ";" offbounds "${OFFBOUNDS}")
  replay(rerr ${DIR}/${NAME}_off.csv ${OFFARG})
  execute_process(COMMAND ${ERR} ${DIR}/${NAME}_off.csv ${DIR}/${NAME}_truth.csv ${offbounds}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "with ${OFFARG} the errors are not beyond the bounds above: the action shows no effect")
  endif()
endif()
file(REMOVE ${DIR}/${NAME}.log)
