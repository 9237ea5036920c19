# six_position.cmake: simulate the six-position set with the ln200 model and
# check the thesis's up/down formulas against the drawn values (updown_check).
#   cmake -DCMD=borenav -DCHECK=updown_check -DSCN=scenario -DDIR=dir -P six_position.cmake
execute_process(COMMAND ${CMD} simulate ${SCN} --imu ln200 --seed 7 --time-column
                        -o ${DIR}/six.log --truth ${DIR}/six_truth.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc})")
endif()
execute_process(COMMAND ${CHECK} ${DIR}/six.log ${DIR}/six_truth.csv 1 RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "up/down estimates outside their bounds (${rc})")
endif()
