# imu_data.cmake: regenerate one data/imu log and compare it with the
# committed one (log_compare, 2 LSB per 1 s sample).
#   cmake -DCMD=borenav -DCMP=log_compare -DSCN=x.scn -DSEED=n -DARGS="a|b"
#         -DNCOL=6|7 -DGOT=got.log -DWANT=want.log -P imu_data.cmake
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE ${GOT})
execute_process(COMMAND ${CMD} simulate ${SCN} --imu ln200 --seed ${SEED} -o ${GOT} ${args}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (exit ${rc}): ${err}")
endif()
execute_process(COMMAND ${CMP} ${GOT} ${WANT} ${NCOL} 3.82e-6 1.23e-4 RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GOT} differs from the committed ${WANT}")
endif()
