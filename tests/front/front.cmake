# The front end's host-side tests (calibration fit, FLP step size, CLI):
# links to bn_host and the simulated session header in this directory.
target_link_libraries(test_calib_fit PRIVATE bn_host)
target_include_directories(test_calib_fit PRIVATE ${CMAKE_CURRENT_LIST_DIR})

# gen_positions: the simulated session as an LN-200 log, for the CLI tests
add_executable(gen_positions ${CMAKE_CURRENT_LIST_DIR}/gen_positions.cpp)
target_include_directories(gen_positions PRIVATE ${CMAKE_CURRENT_LIST_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_options(gen_positions PRIVATE ${BN_CXX_WARNINGS})

set(bn_front_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_front)
file(MAKE_DIRECTORY ${bn_front_dir})
set(bn_expect ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
set(bn_cal_site "--rate|10|--lat|51.0794278|--height|1106.6")

add_test(NAME cli.calibrate.gen_logs
         COMMAND ${CMAKE_COMMAND} -E chdir ${bn_front_dir} sh -c
                 "$<TARGET_FILE:gen_positions> -o six.log && $<TARGET_FILE:gen_positions> --ups z,-z -o two.log && $<TARGET_FILE:gen_positions> --rotating -o rotating.log && $<TARGET_FILE:gen_positions> --noise-free -o clean.log && $<TARGET_FILE:gen_positions> --error-free -o exact.log")
set_tests_properties(cli.calibrate.gen_logs PROPERTIES LABELS cli FIXTURES_SETUP front_logs)

# name, exit code, stderr regex, stdout regexes ('|'), arguments after `calibrate`
function(bn_calibrate_expect name rc err_re out_re args)
  add_test(NAME cli.calibrate.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=calibrate|${args}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" "-DOUT_RE=${out_re}"
                   -P ${bn_expect})
  set_tests_properties(cli.calibrate.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED front_logs)
endfunction()

bn_calibrate_expect(six 0 "lsq calibration written to" "6 static windows|b_x_mps2,0\\.001[78]|up/down"
                    "${bn_front_dir}/six.log|${bn_cal_site}|-o|${bn_front_dir}/six.cfg")
bn_calibrate_expect(six_updown 0 "updown calibration written to" "gyro_drift_dph"
                    "${bn_front_dir}/six.log|${bn_cal_site}|--method|updown|-o|${bn_front_dir}/six_ud.cfg")
bn_calibrate_expect(rotating 1 "rotating\\.log: no static window of at least 60 s found: the log is not stationary" ""
                    "${bn_front_dir}/rotating.log|${bn_cal_site}|-o|${bn_front_dir}/rot.cfg")
bn_calibrate_expect(two_positions 1 "unobservable: the x-axis sensitivities.*y-axis sensitivities" ""
                    "${bn_front_dir}/two.log|${bn_cal_site}|-o|${bn_front_dir}/two.cfg")
bn_calibrate_expect(no_output 2 "-o FILE is required" "" "${bn_front_dir}/six.log|${bn_cal_site}")
bn_calibrate_expect(bad_method 2 "--method: 'best' is not lsq or updown" ""
                    "${bn_front_dir}/six.log|${bn_cal_site}|--method|best|-o|x.cfg")

# borenav replay's front-end options (frontend.h)
set(bn_rp_site "--rate|10|--lat|51.0794278|--lon|-114.132858|--height|1106.6")
function(bn_replay_front_expect name rc err_re args)
  add_test(NAME cli.replay_front.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=replay|${args}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" -P ${bn_expect})
  set_tests_properties(cli.replay_front.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED front_logs)
endfunction()
file(WRITE ${bn_front_dir}/bad.cfg "accel_bias_mps2 = 0 0 0\naccel_sm = 0 0 0 0 0 0 0 0\ngyro_bias_dph = 0 0 0\n")
bn_replay_front_expect(align_calibrated 0 "aligned on the first 2900 samples"
  "${bn_front_dir}/six.log|${bn_rp_site}|--align-seconds|290|--calibration|${bn_front_dir}/six.cfg|--hold-height|-o|${bn_front_dir}/six_traj.csv")
bn_replay_front_expect(align_flp 0 "aligned on the first 2900 samples \\(2850 averaged after the FLP warm-up\\)"
  "${bn_front_dir}/six.log|${bn_rp_site}|--align-seconds|290|--flp-order|50|--flp-mu|0.01|--hold-height|-o|${bn_front_dir}/six_flp.csv")
bn_replay_front_expect(flp_needs_align 2 "--flp-order and --flp-mu filter the alignment window: they need --align-seconds"
  "${bn_front_dir}/six.log|${bn_rp_site}|--attitude|0,0,0|--flp-order|50")
bn_replay_front_expect(att_and_align 2 "--attitude and --align-seconds exclude each other"
  "${bn_front_dir}/six.log|${bn_rp_site}|--attitude|0,0,0|--align-seconds|10")
bn_replay_front_expect(flp_mu_range 2 "--flp-mu: 2 is out of the valid range \\(0, 2\\)"
  "${bn_front_dir}/six.log|${bn_rp_site}|--align-seconds|10|--flp-mu|2")
bn_replay_front_expect(bad_calibration 1 "bad\\.cfg:2: accel_sm: expected 9 numbers, found 8"
  "${bn_front_dir}/six.log|${bn_rp_site}|--attitude|0,0,0|--calibration|${bn_front_dir}/bad.cfg")
bn_replay_front_expect(missing_calibration 3 "no_such\\.cfg:0: cannot open"
  "${bn_front_dir}/six.log|${bn_rp_site}|--attitude|0,0,0|--calibration|${bn_front_dir}/no_such.cfg")
bn_replay_front_expect(lowpass_rotating 0 "rotating\\.log:2: warning: the tool turns faster than the low-pass cut-off \\(0\\.02 rad/s\\)"
  "${bn_front_dir}/rotating.log|${bn_rp_site}|--attitude|0,0,0|--lowpass-cutoff|0.02|-o|${bn_front_dir}/rot.csv")
bn_replay_front_expect(lowpass_nyquist 2 "--lowpass-cutoff: 40 rad/s is not below the Nyquist frequency"
  "${bn_front_dir}/six.log|${bn_rp_site}|--attitude|0,0,0|--lowpass-cutoff|40")
bn_replay_front_expect(align_too_long 1 "the log ends \\(18500 samples\\) before the --align-seconds window of 5000 s"
  "${bn_front_dir}/six.log|${bn_rp_site}|--align-seconds|5000")

target_link_libraries(test_flp_tools PRIVATE bn_host)
# bench_flp_thesis (tests/bench) uses the FLP helpers of bn_host; benchmarks
# are defined after the area .cmake files, so the link is deferred.
cmake_language(DEFER CALL target_link_libraries bench_flp_thesis PRIVATE bn_host)
# The low-pass runs inside bn_nav_step behind the stationary detector: on the
# vibration test the detector's decisions (the stationary column) with
# --lowpass-cutoff 0.02 are exactly those without it; only the navigation
# sees the filtered samples.
set(bn_lp_args "${PROJECT_SOURCE_DIR}/data/imu/vibration_test_ln200_1hz.log|--time-column|--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|0.3,-0.2,97.675|--zupt|auto|--height-aid|1106.6")
add_test(NAME cli.replay_front.lowpass_behind_detector_ref
         COMMAND $<TARGET_FILE:borenav_cli> replay ${PROJECT_SOURCE_DIR}/data/imu/vibration_test_ln200_1hz.log
                 --time-column --rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6
                 --attitude 0.3,-0.2,97.675 --zupt auto --height-aid 1106.6 -o ${bn_front_dir}/lp_ref.csv)
set_tests_properties(cli.replay_front.lowpass_behind_detector_ref PROPERTIES LABELS cli
                     FIXTURES_SETUP lp_ref)
set(bn_lp_tols "t_s=0|lat_deg=1|lon_deg=1|h_m=1e9|east_m=1e9|north_m=1e9|up_m=1e9|ve_mps=1e9|vn_mps=1e9|vu_mps=1e9|pitch_deg=1e9|roll_deg=1e9|azimuth_deg=1e9|sigma_e_m=1e9|sigma_n_m=1e9|sigma_u_m=1e9|sigma_ve_mps=1e9|sigma_vn_mps=1e9|sigma_vu_mps=1e9|sigma_tilt_e_deg=1e9|sigma_tilt_n_deg=1e9|sigma_azimuth_deg=1e9|stationary=0|zupt_ratio=1e9|zaru_ratio=1e9|height_ratio=1e9|flags=1e9")
add_test(NAME cli.replay_front.lowpass_behind_detector
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:borenav_cli>" "-DCMP=$<TARGET_FILE:csv_compare>"
                 "-DARGS=replay|${bn_lp_args}|--lowpass-cutoff|0.02" "-DOUT=${bn_front_dir}/lp.csv"
                 "-DWANT=${bn_front_dir}/lp_ref.csv" "-DTOLS=${bn_lp_tols}"
                 -P ${PROJECT_SOURCE_DIR}/tests/golden/scripts/replay_compare.cmake)
set_tests_properties(cli.replay_front.lowpass_behind_detector PROPERTIES LABELS cli
                     FIXTURES_REQUIRED lp_ref)

# End to end, error-free: the first hold is +z up at azimuth 0.7 rad =
# 40.1070457 deg, pitch = roll = 0.  Exact readings aligned over 290 s give
# it to rounding (the CSV's 1e-7 deg); the regexes accept +-1e-5 deg
# (1.7e-7 rad, inside the issue's 1e-6 rad; float: the 1e-7 relative
# rounding of the rates moves the azimuth by ~2e-7 rad).
set(bn_att_re "290\\.000000,[^\n]*,-?0\\.00000[0-9]+,-?0\\.00000[0-9]+,40\\.1070[345][0-9]*\n")
add_test(NAME cli.replay_front.align_exact
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_front_dir}/exact.log|${bn_rp_site}|--align-seconds|290|--hold-height"
                 -DWANT_RC=0 "-DOUT_RE=${bn_att_re}" -P ${bn_expect})
set_tests_properties(cli.replay_front.align_exact PROPERTIES LABELS cli FIXTURES_REQUIRED front_logs)
# With sensor errors but no noise, the calibration recovers the errors
# exactly (the model is exact), so calibrate -> replay --calibration gives
# the true attitude again.
add_test(NAME cli.calibrate.clean
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=calibrate|${bn_front_dir}/clean.log|${bn_cal_site}|-o|${bn_front_dir}/clean.cfg"
                 -DWANT_RC=0 -P ${bn_expect})
set_tests_properties(cli.calibrate.clean PROPERTIES LABELS cli FIXTURES_REQUIRED front_logs
                     FIXTURES_SETUP front_clean_cal)
add_test(NAME cli.replay_front.align_calibrated_exact
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_front_dir}/clean.log|${bn_rp_site}|--calibration|${bn_front_dir}/clean.cfg|--align-seconds|290|--hold-height"
                 -DWANT_RC=0 "-DOUT_RE=${bn_att_re}" -P ${bn_expect})
set_tests_properties(cli.replay_front.align_calibrated_exact PROPERTIES LABELS cli
                     FIXTURES_REQUIRED "front_logs;front_clean_cal")
target_link_libraries(test_flp_arw PRIVATE bn_host)

# The simulator's error-free static preset (data/sim/static_1hz.log: level
# within 0.3/-0.2 deg, heading 97.675 deg, 20 min at 1 Hz), aligned by
# replay on its first 600 s: the true attitude within 5e-5 deg (8.7e-7 rad,
# inside the issue's 1e-6 rad; measured 0 in double, 1e-5 deg in float).
add_test(NAME cli.replay_front.align_sim_static
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${PROJECT_SOURCE_DIR}/data/sim/static_1hz.log|--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--align-seconds|600|--hold-height"
                 -DROW=1 "-DCOLS=11|12|13" "-DWANT=0.3|-0.2|97.675" -DTOL=0.00005
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/check_row.cmake)
set_tests_properties(cli.replay_front.align_sim_static PROPERTIES LABELS cli)

# The simulator's six calibration presets (borenav simulate --preset
# cal-xup ... cal-zdown, error-free), concatenated: calibrate must find the
# six windows with the orientations the presets name and fit zero errors
# (7 decimals of the report), which ties calibrate's axes to the simulator's.
add_test(NAME cli.calibrate.sim_presets
         COMMAND ${CMAKE_COMMAND} -E chdir ${bn_front_dir} sh -c
                 "rm -f sim6.log && for p in cal-xup cal-xdown cal-yup cal-ydown cal-zup cal-zdown; do $<TARGET_FILE:borenav_cli> simulate --preset $p --rate 1 --form rates -o $p.log && grep -v '^#' $p.log >> sim6.log || exit 1; done")
set_tests_properties(cli.calibrate.sim_presets PROPERTIES LABELS cli FIXTURES_SETUP front_sim6)
bn_calibrate_expect(sim_six 0 "lsq calibration written to"
  "6 static windows|\n1,[^\n]*,\\+x,|\n2,[^\n]*,-x,|\n3,[^\n]*,\\+y,|\n4,[^\n]*,-y,|\n5,[^\n]*,\\+z,|\n6,[^\n]*,-z,|b_x_mps2,-?0\\.0000000,|S_xy,-?0\\.0000000,|S_zz,-?0\\.0000000,|bg_y_dph,-?0\\.0000,"
  "${bn_front_dir}/sim6.log|--rate|1|--lat|51.0794278|--height|1106.6|-o|${bn_front_dir}/sim6.cfg")
set_tests_properties(cli.calibrate.sim_six PROPERTIES FIXTURES_REQUIRED "front_logs;front_sim6")
target_link_libraries(test_calib_lsq_ln200 PRIVATE bn_host)
target_link_libraries(test_lpf_vibration PRIVATE bn_host)
