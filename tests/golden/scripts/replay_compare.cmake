# replay_compare.cmake: replay a log, then compare the trajectory column by
# column with an expected CSV (tests/golden/csv_compare).
#   cmake -DCMD=borenav -DCMP=csv_compare -DARGS="replay|LOG|..." -DOUT=got.csv
#         -DWANT=want.csv -DTOLS="col=tol|col=tol" [-DEVERY=N] -P replay_compare.cmake
string(REPLACE "|" ";" args "${ARGS}")
string(REPLACE "|" ";" tols "${TOLS}")
file(REMOVE ${OUT})
execute_process(COMMAND ${CMD} ${args} -o ${OUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay failed (exit ${rc}): ${err}")
endif()
set(every "")
if(DEFINED EVERY)
  set(every --every ${EVERY})
endif()
execute_process(COMMAND ${CMP} ${OUT} ${WANT} ${tols} ${every} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} differs from ${WANT} beyond the tolerances above")
endif()
