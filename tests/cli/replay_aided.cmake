# CLI tests of the aided replay (label cli): option refusals, bad aiding
# files with file:line, and the filter's output columns.  The filter's
# accuracy is tested against simulator truth in tests/accuracy.
set(bn_aid_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_replay_aided)
file(MAKE_DIRECTORY ${bn_aid_dir})
file(WRITE ${bn_aid_dir}/overlap.csv "t_start_s,t_end_s\n0,100\n90,200\n")
file(WRITE ${bn_aid_dir}/reversed.csv "t_start_s,t_end_s\n# a comment\n50,40\n")
file(WRITE ${bn_aid_dir}/nocols.csv "start,end\n0,100\n")
file(WRITE ${bn_aid_dir}/sched.csv "t_start_s,t_end_s\n0,600\n")
file(WRITE ${bn_aid_dir}/height_back.csv "t_s,h_m\n0,1106.6\n10,1106.6\n5,1106.6\n")

bn_replay_expect(aided_hold_and_aid 2 "--hold-height and --height-aid both fix the height"
                 "${bn_sample_log}|${bn_start}|--hold-height|--height-aid|1106.6")
file(WRITE ${bn_aid_dir}/bad.imu "# an IMU specification with a key the format does not have\nno_such_key = 1\n")
bn_replay_expect(aided_imu_bad_key 1 "bad\\.imu:2: unknown key 'no_such_key'"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--imu|${bn_aid_dir}/bad.imu")
bn_replay_expect(aided_imu_unknown 3 "ln300:0: cannot open \\(not ideal, ln200 or a readable file\\)"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--imu|ln300")
bn_replay_expect(aided_zupt_sigma 2 "--zupt-sigma: -1 is out of the valid range \\(0, 10\\] m/s"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--zupt-sigma|-1")
bn_replay_expect(aided_schedule_overlap 1 "overlap\\.csv:3: intervals must be sorted and must not overlap"
                 "${bn_sample_log}|${bn_start}|--zupt|${bn_aid_dir}/overlap.csv")
bn_replay_expect(aided_schedule_reversed 1 "reversed\\.csv:3: t_end_s must be after t_start_s"
                 "${bn_sample_log}|${bn_start}|--zupt|${bn_aid_dir}/reversed.csv")
bn_replay_expect(aided_schedule_columns 1 "nocols\\.csv:1: needs the columns t_start_s,t_end_s"
                 "${bn_sample_log}|${bn_start}|--zupt|${bn_aid_dir}/nocols.csv")
bn_replay_expect(aided_schedule_missing 3 "no_such\\.csv:0: cannot open"
                 "${bn_sample_log}|${bn_start}|--zupt|${bn_aid_dir}/no_such.csv")
bn_replay_expect(aided_height_backwards 1 "height_back\\.csv:4: t_s = 5 does not increase \\(line 3 has 10\\)"
                 "${bn_sample_log}|${bn_start}|--height-aid|${bn_aid_dir}/height_back.csv")

# the filter's columns follow the trajectory's, and the summary accounts for its updates
add_test(NAME cli.replay.aided_columns
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_sample_log}|${bn_start}|--zupt|auto|--height-aid|1106.6|--output-rate|0.01"
                 -DWANT_RC=0
                 "-DOUT_RE=^t_s,lat_deg,lon_deg,h_m,east_m,north_m,up_m,ve_mps,vn_mps,vu_mps,pitch_deg,roll_deg,azimuth_deg,sigma_e_m,sigma_n_m,sigma_u_m,sigma_ve_mps,sigma_vn_mps,sigma_vu_mps,sigma_tilt_e_deg,sigma_tilt_n_deg,sigma_azimuth_deg,stationary,zupt_ratio,zaru_ratio,height_ratio,flags\n"
                 "-DERR_RE=filter: 1500 predictions, [0-9]+ ZUPT epochs, [0-9]+ ZARU, 1500 height updates"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
set_tests_properties(cli.replay.aided_columns PROPERTIES LABELS cli)
# a schedule forces the decision: the first 600 s are stationary (the sample
# log's rest), so ZUPTs happen there at every 1 Hz prediction: 600 of them
add_test(NAME cli.replay.aided_schedule
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_sample_log}|${bn_start}|--zupt|${bn_aid_dir}/sched.csv|--output-rate|0.01"
                 -DWANT_RC=0 "-DERR_RE=filter: 1500 predictions, 600 ZUPT epochs"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
set_tests_properties(cli.replay.aided_schedule PROPERTIES LABELS cli)

# Smoothing and backward correction against the sample log's truth.  The
# detector leaves "stationary" at the first turning sample, so the turns
# (90 s each, about the IMU's centre) run without ZUPT, and the 1 Hz
# mechanization's velocity error at each turn's start (about 1.4 cm/s, the
# turns start and stop within one sample, data/README.md) integrates over
# them: the smoother's worst east error is 0.83 m (at t = 916 s), bound
# 1.2 m; its azimuth error 0.0013 deg, bound 0.05 deg (the ZUPT/ZARU taken
# at the start of turns before the detector's immediate exit cost 0.12 deg).
# The backward correction: 1 m and 1 deg, as measured below.
bn_replay_expect(smooth_needs_filter 2 "--smooth needs the filter"
                 "${bn_sample_log}|${bn_start}|--smooth")
bn_replay_expect(smooth_and_backward 2 "--smooth and --backward-correction are alternatives"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--smooth|--backward-correction")
bn_replay_expect(backward_needs_zupt 2 "--backward-correction needs ZUPT stations"
                 "${bn_sample_log}|${bn_start}|--height-aid|1106.6|--backward-correction")
set(bn_truth_tols "t_s=0|lat_deg=1|lon_deg=1|h_m=0.05|up_m=0.05|ve_mps=0.05|vn_mps=0.05|vu_mps=0.01|pitch_deg=0.02|roll_deg=0.02")
foreach(mode smooth backward)
  if(mode STREQUAL "smooth")
    set(flag "--smooth")
    set(tols "${bn_truth_tols}|east_m=1.2|north_m=1.2|azimuth_deg=0.05")
  else()
    set(flag "--backward-correction")
    set(tols "${bn_truth_tols}|east_m=1.0|north_m=1.0|azimuth_deg=1.0")
  endif()
  add_test(NAME golden.replay_truth_${mode}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:borenav_cli>" "-DCMP=$<TARGET_FILE:csv_compare>"
                   "-DARGS=replay|${bn_sample_log}|${bn_start}|--zupt|auto|--height-aid|1106.6|${flag}"
                   "-DOUT=${bn_aid_dir}/truth_${mode}.csv" "-DWANT=${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv"
                   "-DTOLS=${tols}|--extra-ok"
                   -P ${PROJECT_SOURCE_DIR}/tests/golden/scripts/replay_compare.cmake)
  set_tests_properties(golden.replay_truth_${mode} PROPERTIES LABELS golden)
endforeach()

# --imu FILE: the built-in ln200 written out (simulate --print-imu) and read
# back configures the filter exactly as --imu ln200 does: byte-identical rows.
add_test(NAME cli.replay.aided_imu_file
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DDIR=${bn_aid_dir}
                 -DLOG=${bn_sample_log} -P ${CMAKE_CURRENT_LIST_DIR}/scripts/imu_file.cmake)
set_tests_properties(cli.replay.aided_imu_file PROPERTIES LABELS cli)
