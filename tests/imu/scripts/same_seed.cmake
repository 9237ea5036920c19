# same_seed.cmake: `borenav simulate --imu ln200` twice with one seed must
# give byte-identical logs, and another seed a different one.
#   cmake -DCMD=exe -DDIR=dir -DSCN=scenario -DCOND=conditions.csv -P same_seed.cmake
foreach(run a b c)
  set(seed 42)
  if(run STREQUAL "c")
    set(seed 43)
  endif()
  execute_process(COMMAND ${CMD} simulate ${SCN} --imu ln200 --seed ${seed} --conditions ${COND}
                          -o ${DIR}/seed_${run}.log RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/seed_a.log ${DIR}/seed_b.log
                RESULT_VARIABLE same)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/seed_a.log ${DIR}/seed_c.log
                RESULT_VARIABLE other)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the same seed gave different logs")
endif()
if(other EQUAL 0)
  message(FATAL_ERROR "seeds 42 and 43 gave the same log")
endif()
message(STATUS "seed 42 twice: identical; seed 43: different")
