# Long runs (issue 9), labels accuracy and soak (the sanitizer workflow
# leaves them out): simulated LN-200 at rest, ZUPT + ZARU + height aided,
# in the build's own precision (the float workflow runs them in float).
#  - 10 h at 1 Hz (seed 3): measured in double and float alike, worst
#    horizontal 0.16 m, end 0.04 m; every sigma finite and positive (no
#    collapse: the smallest velocity sigma 0.86 mm/s, tilt 0.017 deg);
#  - 1 h at 400 Hz (seed 4, increments): worst horizontal below 5 mm.
# Float against double on the same logs (docs/accuracy.md): 0.1 mm, azimuth
# 1e-3 deg (1 Hz) and 1.6e-3 deg (400 Hz).  Bounds: 0.5 m and 0.05 m.
set(bn_long_dir ${CMAKE_CURRENT_BINARY_DIR}/long_runs)
file(MAKE_DIRECTORY ${bn_long_dir})
set(bn_site "--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|0.3,-0.2,97.675|--zupt|auto|--height-aid|1106.6")
add_test(NAME accuracy.long_10h_1hz
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DERR=$<TARGET_FILE:traj_error>
                 -DSCN=${PROJECT_SOURCE_DIR}/data/sim/static.scn -DDIR=${bn_long_dir} -DHOLD=36000
                 -DLOGRATE=1 "-DSIMARGS=--seed|3|--time-column"
                 "-DRPARGS=--time-column|--rate|1|${bn_site}" -DNAME=10h "-DBOUNDS=0.5|0.5"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/long_run.cmake)
add_test(NAME accuracy.long_1h_400hz
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DERR=$<TARGET_FILE:traj_error>
                 -DSCN=${PROJECT_SOURCE_DIR}/data/sim/static.scn -DDIR=${bn_long_dir} -DHOLD=3600
                 -DLOGRATE=400 "-DSIMARGS=--seed|4|--truth-rate|1"
                 "-DRPARGS=--increments|--rate|400|${bn_site}|--output-rate|1" -DNAME=1h400 "-DBOUNDS=0.05|0.05"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/long_run.cmake)
set_tests_properties(accuracy.long_10h_1hz accuracy.long_1h_400hz PROPERTIES
                     LABELS "accuracy;soak" TIMEOUT 900)
