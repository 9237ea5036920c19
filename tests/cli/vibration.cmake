# The thesis's vibration test on the committed dataset data/imu/vibration_test
# (1 Hz, LN-200 errors, 10 min still then 5 x 2 min at 20 g p-p axial and
# 6 g p-p lateral / 2 min still; height aided throughout).  Labels accuracy.
# Measured (docs/accuracy.md):
#  - the filter without noise adaptation (the thesis's fixed noise model):
#    end 2480 m N / 214 m E, the thesis's 1200 m / 170 m within a factor of
#    2.1 and 1.3: the scenario is as hard as the thesis's; bound: at least
#    1000 m;
#  - forward, adaptive: end 92 m horizontal (53 N, 75 E), max 473 m;
#  - smoothed: max 92 m.
# Bounds are 1.5x the measured figures: they catch a regression, and the
# thesis's 9 m / 7 m goal is not met (docs/accuracy.md says why).
add_executable(traj_error ${CMAKE_CURRENT_LIST_DIR}/traj_error.cpp)
target_link_libraries(traj_error PRIVATE bn_host)
set(bn_vib_log ${PROJECT_SOURCE_DIR}/data/imu/vibration_test_ln200_1hz.log)
set(bn_vib_truth ${PROJECT_SOURCE_DIR}/data/imu/vibration_test_ln200_1hz_truth.csv)
set(bn_vib_args "${bn_vib_log}|--time-column|--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|0.3,-0.2,97.675|--zupt|auto|--height-aid|1106.6")
set(bn_vib_dir ${CMAKE_CURRENT_BINARY_DIR}/vibration)
file(MAKE_DIRECTORY ${bn_vib_dir})
function(bn_vib_test name extra bounds)
  add_test(NAME accuracy.vibration_${name}
           COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DERR=$<TARGET_FILE:traj_error>
                   "-DARGS=replay|${bn_vib_args}${extra}" -DOUT=${bn_vib_dir}/${name}.csv
                   -DTRUTH=${bn_vib_truth} "-DBOUNDS=${bounds}"
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/traj_error.cmake)
  set_tests_properties(accuracy.vibration_${name} PROPERTIES LABELS accuracy)
endfunction()
bn_vib_test(fixed_noise "|--no-noise-adaptation" "1e9|1e9|1000")
bn_vib_test(forward "" "710|140")
bn_vib_test(smoothed "|--smooth" "140|140")

add_executable(mc_nees ${CMAKE_CURRENT_LIST_DIR}/mc_nees.cpp)
target_link_libraries(mc_nees PRIVATE bn_host)

# Consistency over a smaller count (issue 9): 5 seeds of the vibration test
# (docs/accuracy.md has 30).  Measured for seeds 1-5: average diagonal NEES
# position 2.01, velocity 9.31 (3 dof; 5-run band [1.25, 5.50]), azimuth in
# its band at 97 % of the epochs.  The filter is optimistic in velocity
# (documented); the bounds hold what is consistent or safe -- position
# below the band's top, azimuth in band at >= 80 % of epochs -- and cap the
# velocity optimism at 20 so that it cannot grow unnoticed.
add_test(NAME accuracy.vibration_monte_carlo_5
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DNEES=$<TARGET_FILE:mc_nees>
                 -DDIR=${bn_vib_dir} -DSCN=${PROJECT_SOURCE_DIR}/data/imu/vibration_test.scn
                 -DCOND=${PROJECT_SOURCE_DIR}/data/imu/vibration_test.conditions.csv
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/monte_carlo.cmake)
set_tests_properties(accuracy.vibration_monte_carlo_5 PROPERTIES LABELS "accuracy;soak" TIMEOUT 600)
