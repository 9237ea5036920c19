# sim_replay.cmake: simulate a scenario, replay its log from the true initial
# state (read from the truth's first row), compare the replay with the truth.
#   cmake -DSIM=borenav -DCMP=truth_compare -DDIR=dir -DNAME=name
#         -DSIM_ARGS="--preset|lab" -DREPLAY_ARGS="--rate|1" -DTOLS="col=tol|..."
#         -P sim_replay.cmake
string(REPLACE "|" ";" sim_args "${SIM_ARGS}")
string(REPLACE "|" ";" replay_args "${REPLAY_ARGS}")
string(REPLACE "|" ";" tols "${TOLS}")
set(log ${DIR}/${NAME}.log)
set(truth ${DIR}/${NAME}_truth.csv)
set(nav ${DIR}/${NAME}_nav.csv)
file(REMOVE ${log} ${truth} ${nav})
execute_process(COMMAND ${SIM} simulate ${sim_args} -o ${log} --truth ${truth}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (exit ${rc}): ${err}")
endif()
file(STRINGS ${truth} rows LIMIT_COUNT 2)
list(GET rows 1 first)
string(REPLACE "," ";" v "${first}")
list(GET v 1 lat)
list(GET v 2 lon)
list(GET v 3 h)
list(GET v 10 pitch)
list(GET v 11 roll)
list(GET v 12 azi)
execute_process(COMMAND ${SIM} replay ${log} --lat ${lat} --lon ${lon} --height ${h}
                        --attitude ${pitch},${roll},${azi} ${replay_args} -o ${nav}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay failed (exit ${rc}): ${err}")
endif()
execute_process(COMMAND ${CMP} ${nav} ${truth} ${tols} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${nav} differs from ${truth} beyond the tolerances above")
endif()
