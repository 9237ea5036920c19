# The IMU error model's tests (issue 6) link the host library bn_host.
foreach(t test_rng test_imu_spec test_imu_model test_allan test_imu_conditions)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE bn_host)
  endif()
endforeach()
foreach(t test_imu_allan_recovery test_imu_six_position)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE bn_host)
  endif()
endforeach()
# bench_imu_model is defined after the area .cmake files are read
# (tests/CMakeLists.txt): its link to bn_host is deferred.
cmake_language(DEFER CALL target_link_libraries bench_imu_model PRIVATE bn_host)
