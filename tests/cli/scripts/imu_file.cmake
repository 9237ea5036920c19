# imu_file.cmake: --imu ln200 and --imu FILE (the same spec, printed) agree.
execute_process(COMMAND ${BN} simulate --imu ln200 --print-imu OUTPUT_FILE ${DIR}/ln200.imu
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate --print-imu failed (${rc})")
endif()
foreach(m ln200 ${DIR}/ln200.imu)
  get_filename_component(n ${m} NAME)
  execute_process(COMMAND ${BN} replay ${LOG} --rate 1 --lat 51.0794278 --lon -114.132858
                          --height 1106.6 --attitude 2,-1.5,30 --zupt auto --height-aid 1106.6
                          --imu ${m} -o ${DIR}/imu_${n}.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "replay --imu ${m} failed (${rc}): ${err}")
  endif()
endforeach()
file(SHA256 ${DIR}/imu_ln200.csv a)
file(SHA256 ${DIR}/imu_ln200.imu.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "--imu ln200 and --imu ln200.imu differ")
endif()
