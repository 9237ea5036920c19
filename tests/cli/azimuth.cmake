# What bounds azimuth (issue 10; docs/drilling.md "What bounds azimuth",
# docs/accuracy.md "Azimuth: single-position, two-position, rotary"):
# simulated wells with LN-200 errors replayed from a coarse alignment with
# ZUPT/ZARU, measured depth and the borehole constraint
# (tests/cli/scripts/azimuth.cmake), stations checked against the truth by
# azimuth_check. The physical limit of a single-position gyrocompass is
# b / (We cos lat): 1 deg/h of turn-on bias at 51.08 deg N is 6.1 deg.
add_executable(azimuth_check ${CMAKE_CURRENT_LIST_DIR}/azimuth_check.cpp)
target_link_libraries(azimuth_check PRIVATE bn_host)
# the same stations over Monte Carlo runs, with chi-square bands
# (tests/common/chi2.h; docs/accuracy.md, "The stations over 30 seeds")
add_executable(station_mc ${CMAKE_CURRENT_LIST_DIR}/station_mc.cpp)
target_link_libraries(station_mc PRIVATE bn_host bn_testlib)
set(bn_az_dir ${CMAKE_CURRENT_BINARY_DIR}/azimuth)
function(bn_az_test name scn seed rate form lat lon h bounds labels timeout)
  add_test(NAME accuracy.azimuth_${name}
           COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DCHECK=$<TARGET_FILE:azimuth_check>
                   -DSCN=${PROJECT_SOURCE_DIR}/data/sim/${scn} -DDIR=${bn_az_dir}/${name}
                   -DSEED=${seed} -DRATE=${rate} -DFORM=${form} -DLAT=${lat} -DLON=${lon} -DH=${h}
                   "-DBOUNDS=${bounds}" -P ${CMAKE_CURRENT_LIST_DIR}/scripts/azimuth.cmake)
  set_tests_properties(accuracy.azimuth_${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()
set(bn_az_site 51.0794278 -114.132858 1106.6)

# The same replay set-up (--survey-noise: the 21-state filter with scale
# factors, the aligned start's azimuth covariance) on the bundled error-free
# 1 Hz well (data/sim/well_1hz.log, 64 min, 6 stations; under a second, so
# it also runs under valgrind in .ci/run, where the simulated wells above
# are too long). Oracle: the simulator's truth. Measured: station azimuth
# rms 0.016 deg, 0.010 m at TD. Bounds: 0.1 deg and 0.1 m (an ideal IMU
# leaves only the coarse alignment's and the filter's linearisation), and
# the NEES at most 1 (the sigmas, 1.05 deg and 0.65 m, are the error
# model's, not the ideal data's: a filter whose sigma collapsed fails).
add_test(NAME cli.replay.survey_noise_well
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DCHECK=$<TARGET_FILE:azimuth_check>
                 -DLOG=${PROJECT_SOURCE_DIR}/data/sim/well_1hz.log
                 -DTRUTH=${PROJECT_SOURCE_DIR}/data/sim/well_1hz_truth.csv
                 -DDEPTH=${PROJECT_SOURCE_DIR}/data/sim/well_1hz_depth.csv
                 -DDIR=${bn_az_dir}/survey_noise_well -DRATE=1 -DFORM=rates
                 -DLAT=51.0794278 -DLON=-114.132858 -DH=1106.6
                 "-DBOUNDS=azi_rms_max=0.1;td_err_max=0.1;azi_nees_max=1;pos_nees_max=1;min_stations=6"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/azimuth.cmake)
set_tests_properties(cli.replay.survey_noise_well PROPERTIES LABELS cli TIMEOUT 300)

# Two-position indexing at every station (data/sim/twopos.scn, 300 m, seed 1;
# about 10 s). Measured: azimuth rms 0.78 deg over the 10 inclined stations,
# mean (error/sigma)^2 3.3, horizontal error at TD 0.56 m (before the rows
# were linearised at the along-axis velocity, bn_nav.h: 0.69 deg, 2.7,
# 0.49 m; F's specific force from the rows' velocity changed them by under
# 3 %; seeds 1-4 average the same, docs/accuracy.md). Bounds: rms
# 1.2 deg (1.5x; a fifth of the single-position limit, so a two-position
# station that stopped separating the biases from the Earth rate fails),
# NEES 8 (the remaining optimism, docs/drilling.md), 1 m at TD.
bn_az_test(two_position twopos.scn 1 10 rates ${bn_az_site}
           "azi_rms_max=1.2;azi_nees_max=8;td_err_max=1.0;min_stations=11" accuracy 300)

# Single-position stations on the same well (data/sim/single.scn, seed 2:
# gyro biases -0.88, -2.07, -0.80 deg/h, a 2-sigma east bias at the start's
# heading). Measured: azimuth rms 8.73 deg, mean (error/sigma)^2 2.8, position
# NEES 5.0 (22 Dec 2026, the depth as distance and the hole line: the
# ellipse's along-hole axis is narrower; 8.83 deg, 2.8 and 4.3 before):
# the physical limit holds, no station removes the east bias
# (e_b . b / (We cos lat) is 10 deg for this draw at the start), and the
# filter's sigma (5.2 deg, flat along the well) says so. Before F took its
# specific force from the rows' velocity (bn_ekf.h) the NEES were 3.8 and
# 3.8 (sigma 4.0 deg, falling along the well); before the rows'
# linearisation at the along-axis velocity (bn_nav.h) 33 and 29. Bounds:
# rms at least 5 deg (half the draw's limit: a filter beating it would be
# using information that is not there), at most 25 deg; azimuth NEES at
# most 6 and position NEES at most 8 (about 2x the measured).
bn_az_test(single_position single.scn 2 10 rates ${bn_az_site}
           "azi_rms_min=5;azi_rms_max=25;azi_nees_max=6;pos_nees_max=8;min_stations=11" accuracy 300)

# The same on seed 3, the draw where the old F's heading information showed
# most (station azimuth NEES 9.9, position 12.9, azimuth rms 11.2 deg).
# Measured: azimuth rms 5.23 deg, NEES 0.95, position NEES 1.15 (5.12,
# 0.91, 1.09 with the depth as window speeds). Bounds:
# both NEES at most 3 (about 3x the measured, a third of the old F's),
# rms at most 15 deg.
bn_az_test(single_position_3 single.scn 3 10 rates ${bn_az_site}
           "azi_rms_max=15;azi_nees_max=3;pos_nees_max=3;min_stations=11" accuracy 300)

# The single-position tilt drift's minimal case (docs/accuracy.md, "Azimuth";
# bn_ekf.h, "The attitude correction and the accelerometer errors"): the
# same well simulated with every error term off but the gyros' white noise
# (tests/cli/imu/gyro_white.imu), replayed with the LN-200 filter of
# --survey-noise (5-6 deg azimuth prior), seed 3. Oracle: the simulator's
# truth, which has no accelerometer error, so the station inclination error
# is the filter's own and must stay flat along the well. Measured (double
# and float): the error moves 0.0017 deg from the first inclined station to
# TD, mean (error/sigma)^2 0.044 (0.041 float); before the accelerometer
# errors' covariance followed the attitude corrections 0.0200 deg and 1.19
# (it grew steadily, 0.013 deg/h, a tilt about north as the azimuth
# estimate wandered). Bounds: 0.006 deg (3.5x the measured, 0.3 of the old)
# and 0.3 (7x the measured, a quarter of the old).
add_test(NAME accuracy.azimuth_tilt_gyro_noise
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DCHECK=$<TARGET_FILE:azimuth_check>
                 -DSCN=${PROJECT_SOURCE_DIR}/data/sim/single.scn -DDIR=${bn_az_dir}/tilt_gyro_noise
                 -DIMU=${CMAKE_CURRENT_LIST_DIR}/imu/gyro_white.imu -DSEED=3 -DRATE=10 -DFORM=rates
                 -DLAT=51.0794278 -DLON=-114.132858 -DH=1106.6
                 "-DBOUNDS=inc_drift_max=0.006;inc_nees_max=0.3;min_stations=11"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/azimuth.cmake)
set_tests_properties(accuracy.azimuth_tilt_gyro_noise PROPERTIES LABELS accuracy TIMEOUT 300)

# Rotary drilling at 60 rpm, single-position stations (data/sim/rotary_well.scn,
# 100 Hz log, seed 1; about a minute, 100 MB of log, removed after). Measured:
# azimuth rms 0.38 deg, mean (error/sigma)^2 0.91, 0.52 m at TD (before F
# took the rows' velocity: 0.34 deg, 1.8, 0.44 m). Bounds:
# rms 0.8 deg (1.5x; an eighth of the single-position limit), NEES 11 (2x),
# 1.2 m at TD (1.6x).
bn_az_test(rotary rotary_well.scn 1 100 increments ${bn_az_site}
           "azi_rms_max=0.8;azi_nees_max=11;td_err_max=1.2;min_stations=11"
           "accuracy;soak" 900)

# The industry anchor: a well of ISCWSA #2's profile at 28 deg N
# (data/sim/iscwsa2.scn, two-position stations, 31 h at 10 Hz, seed 7;
# a few minutes). Standard MWD (ISCWSA MWD model) gives a 1-sigma ellipse
# of 8.5 x 2.8 m at TD. Measured (22 Dec 2026, depth as distance and the
# hole line): filter ellipse 2.18 x 0.58 m (2.46 x 1.80 with the depth as
# window speeds), actual horizontal error 0.79 m (0.49), azimuth rms 0.17
# deg over 113 inclined stations (seeds 1-5 and 7: docs/accuracy.md, rms
# 3.35 m, mean NEES at TD 3.56, the cross-track axis 1.5x optimistic; the
# 8.5 m bound is per seed); station inclination mean (error/sigma)^2 2.25
# (2.09 before; 4.67 before the feedback turned the accelerometer errors'
# covariance, bn_ekf.h).
# Bounds: the ellipse's semi-major axis below MWD's semi-minor (2.8 m: the
# filter's own 1-sigma beats MWD in every direction), the actual error
# below MWD's semi-major (8.5 m), azimuth rms 0.5 deg (about 2x),
# inclination NEES 3.5 (1.7x; three quarters of the old).
bn_az_test(iscwsa2 iscwsa2.scn 7 10 rates 28 0 0
           "major_max=2.8;minor_max=2.8;td_err_max=8.5;azi_rms_max=0.5;inc_nees_max=3.5;min_stations=130"
           "accuracy;soak" 1800)

# The stations' Monte Carlo consistency (docs/accuracy.md, "The stations
# over 30 seeds" and "Measured depth as a distance and the hole line"): the
# 300 m single-position well, seeds 1-30, each simulated with a depth log of
# 5 mm white reading error (told to the filter; ZUPT veto at 3 cm: sqrt 2 x
# 5 mm is the difference of two readings) and replayed as above (measured
# depth as along-hole distance, borehole constraint and hole line), then
# station_mc: per station the mean over the runs of each NEES against its
# two-sided 95 % chi-square band for 30 runs (inc, azi 1 dof: [0.560,
# 1.566]; hor 2 dof: [1.349, 2.777]). Oracle: the simulator's truth and the
# chi-square distribution (tests/common/chi2.h). Measured (22 Dec 2026):
# azimuth 1.19-1.36 on all 10 inclined stations (in the band); inclination
# mean 1.18 (the vertical stations 2.4-2.5: the tilt's length, not
# Gaussian); TVD 0.009-1.05, none above the band, 8 of 12 in it, the first
# four below (the simulated start is exact, the filter told 1 mm by
# --start-sigma 0.001; with the default 1 cm, 0.005-0.75 and half below:
# the datum's sigma with no error behind it); horizontal 2.0-2.98 on the inclined stations, 9 of 12
# above the Gaussian band. That is the heading's second order: with a 5 deg
# gyrocompass sigma the error along the hole is D (1 - cos dpsi), so the
# NEES is about x + x^2 / 3 with x = (dpsi / sigma)^2 (mean 2 if the
# azimuth sigma is right; 1.30 + 1.30^2 = 3.0 with the measured azimuth
# ANEES, as measured), and the mean of 30 such draws has a standard
# deviation of 0.83 (Var(x + x^2/3) = 2 + 96/9 + 8 for chi-square x), not
# the 0.36 the 2-dof band assumes. Bounds: the azimuth in the band on every
# inclined station; the inclination's mean below the band's top; the
# horizontal mean ANEES below 2 + 2 x 0.83 = 3.66 (an azimuth sigma 1.25x
# optimistic, ANEES 1.56 at the band's top, would give 4.0); no more than one station's TVD above the
# band (before the station's state was taken 5 s before the end of its
# stationary period, cli/stations.h, 4 of 12 were: the ZUPTs held the
# position while a slow start of the pipe went undetected; the depth as
# window speeds put 11 of 12 above) and at least 60 % of them in it (the
# 1 cm start prior leaves 50 %, the window speeds 8 %).
# About 140 s (30 simulations and replays; label soak, so not in the asan
# phase of .ci/run). Double build only: the listing's arithmetic is double
# in both builds, and the float core is held to the double one by the soak
# and long tests; a float run would add its 140-180 s to CI's float phase.
if(NOT BORENAV_REAL_FLOAT)
  add_test(NAME accuracy.stations_monte_carlo_30
           COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DMC=$<TARGET_FILE:station_mc>
                   -DSCN=${PROJECT_SOURCE_DIR}/data/sim/single.scn
                   -DDIR=${bn_az_dir}/stations_mc -DRUNS=30 -DRATE=10 -DFORM=rates
                   -DLAT=51.0794278 -DLON=-114.132858 -DH=1106.6
                   -DDEPTH_NOISE=0.005 -DDEPTH_STILL=0.03 -DSTART_SIGMA=0.001
                   "-DBOUNDS=azi_in_band_min=100;hor_anees_max=3.66;inc_anees_max=1.566;tvd_above_max=10;tvd_in_band_min=60;min_runs=30"
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/station_mc.cmake)
  set_tests_properties(accuracy.stations_monte_carlo_30 PROPERTIES LABELS "accuracy;soak" TIMEOUT 1800)
endif()
