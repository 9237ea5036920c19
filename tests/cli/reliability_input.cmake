# Reliability of the input (issue 11, docs/reliability.md "Input files and
# options"): every file reader and every subcommand's option values, one
# bad case a row.  Each runs the tool and checks the exit code (1 bad data,
# 2 bad usage, 3 I/O: docs/cli.md) and that stderr names the place
# (`file:line:`) or the option and its valid range.  The bad files are in
# tests/cli/bad/ (small, made by hand; the NUL and ESC bytes are real);
# the overlong line is written here at configure time.
target_link_libraries(test_input_reliability PRIVATE bn_host)

set(bn_rel_bad ${CMAKE_CURRENT_LIST_DIR}/bad)
set(bn_rel_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_reliability)
file(MAKE_DIRECTORY ${bn_rel_dir})
set(bn_rel_start "--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|2,-1.5,30")
set(bn_rel_log ${PROJECT_SOURCE_DIR}/data/sample_1hz.log)
string(REPEAT "1" 70000 bn_rel_long)
file(WRITE ${bn_rel_dir}/overlong.log "0 0 7.29e-5 0 0 9.81\n${bn_rel_long}\n0 0 7.29e-5 0 0 9.81\n")
# a line of exactly the limit (65535 bytes) is read: six numbers padded with blanks
string(REPEAT " " 65515 bn_rel_pad)
file(WRITE ${bn_rel_dir}/longest.log "0 0 7.29e-5 0 0 9.81${bn_rel_pad}\n0 0 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_rel_dir}/overlong.csv "t_s,md_m\n0,100\n${bn_rel_long}\n")

# name, exit code, stderr regex, '|'-separated arguments (the subcommand first).
# A replay gets `-o FILE` and, when it fails, must leave no FILE behind
# (not when the row after it checks stdout with -DOUT_RE=...).
function(bn_rel name rc err_re args)
  set(extra "")
  set(cmdargs "${args}")
  if(args MATCHES "^replay\\|" AND NOT "${ARGN}" MATCHES "OUT_RE")
    set(out ${bn_rel_dir}/${name}.csv)
    set(cmdargs "${args}|-o|${out}")
    if(NOT rc EQUAL 0)
      set(extra -DNO_FILE=${out})
    endif()
    list(APPEND extra -DPRE_CLEAN=${out})
  endif()
  add_test(NAME cli.reliability.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=${cmdargs}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" ${extra} ${ARGN}
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
  set_tests_properties(cli.reliability.${name} PROPERTIES LABELS cli)
endfunction()

set(B ${bn_rel_bad})
set(S ${bn_rel_start})
# --- the LN-200 log (replay), default --on-bad-line error: exit 1 at the line
bn_rel(log_text 1 "text\\.log:4: column 5 \\(fy\\): 'O\\.1' is not a number" "replay|${B}/text.log|${S}")
bn_rel(log_columns 1 "columns\\.log:3: expected 6 numbers \\(wx wy wz fx fy fz\\), found 5" "replay|${B}/columns.log|${S}")
bn_rel(log_nan 1 "nan\\.log:2: column 3 \\(wz\\): 'nan' is not finite" "replay|${B}/nan.log|${S}")
bn_rel(log_inf 1 "inf\\.log:2: column 6 \\(fz\\): '-Inf' is not finite" "replay|${B}/inf.log|${S}")
# the limits: 2 x the --imu range (ln200: 1000 deg/s = 17.45 rad/s, 40 g = 392.3 m/s^2)
bn_rel(log_gyro_range 1 "gyro_range\\.log:2: column 3 \\(wz\\): 50 rad/s is beyond the sensor's limit of 34\\.91 rad/s \\(2 x the --imu ln200 range of 1000 deg/s, 40 g\\)"
       "replay|${B}/gyro_range.log|${S}")
bn_rel(log_accel_range 1 "accel_range\\.log:3: column 6 \\(fz\\): 1000 m/s\\^2 is beyond the sensor's limit of 784\\.5 m/s\\^2"
       "replay|${B}/accel_range.log|${S}")
# an IMU without a range (ideal) sets no limit: the same line is read
bn_rel(log_range_ideal 0 "accel_range\\.log: 3 lines = 3 samples used" "replay|${B}/accel_range.log|${S}|--imu|ideal")
bn_rel(log_nul 1 "nul\\.log:2: control character 0x00 at byte 14 \\(binary data\\?\\)" "replay|${B}/nul.log|${S}")
bn_rel(log_escape 1 "escape\\.log:2: control character 0x1b at byte 1" "replay|${B}/escape.log|${S}")
bn_rel(log_overlong 1 "overlong\\.log:2: line longer than 65535 bytes" "replay|${bn_rel_dir}/overlong.log|${S}")
bn_rel(log_longest 0 "longest\\.log: 2 lines = 2 samples used" "replay|${bn_rel_dir}/longest.log|${S}")
bn_rel(log_empty 1 "empty\\.log: no samples in the log" "replay|${B}/empty.log|${S}")
bn_rel(log_comments_only 1 "comments_only\\.log: no samples in the log" "replay|${B}/comments_only.log|${S}")
bn_rel(log_time_repeat 1 "time_repeat\\.log:3: time t_s = 2 does not increase \\(repeats line 2\\)"
       "replay|${B}/time_repeat.log|${S}|--time-column")
bn_rel(log_time_back 1 "time_back\\.log:3: time t_s = 1\\.5 does not increase \\(line 2 has 2\\)"
       "replay|${B}/time_back.log|${S}|--time-column")
bn_rel(log_time_absurd 1 "time_absurd\\.log:2: column 1 \\(t_s\\): 2e\\+12 s is beyond the limit of 1e\\+10 s"
       "replay|${B}/time_absurd.log|${S}|--time-column")
# the summary after a stop accounts for the lines read
bn_rel(log_summary_stop 1 "text\\.log: 4 lines = 2 samples used \\+ 1 comment/blank \\+ 0 skipped \\+ 1 rejected; lines after line 4 not read"
       "replay|${B}/text.log|${S}")
# CRLF line ends and a missing final newline are accepted
bn_rel(log_crlf_nofinal 0 "crlf_nofinal\\.log: 4 lines = 3 samples used \\+ 1 comment/blank \\+ 0 skipped \\+ 0 rejected\n"
       "replay|${B}/crlf_nofinal.log|${S}" "-DOUT_RE=\n3\\.000000,")

# --- --on-bad-line skip: every line accounted for (16 = 7 + 3 + 6 + 0), the
# skipped lines' intervals kept (13 data lines: the last row at 13 s)
bn_rel(skip_mixed 0 "mixed\\.log: 16 lines = 7 samples used \\+ 3 comment/blank \\+ 6 skipped \\(2 wrong column count from line 6, 1 not a number from line 4, 1 NaN or Inf from line 8, 1 absurd magnitude from line 10, 1 control character from line 11\\) \\+ 0 rejected\n"
       "replay|${B}/mixed.log|${S}|--on-bad-line|skip" "-DOUT_RE=\n13\\.000000,[^\n]*\n$")
bn_rel(skip_warns 0 "mixed\\.log:4: column 5 \\(fy\\): 'zero' is not a number \\(line skipped\\)"
       "replay|${B}/mixed.log|${S}|--on-bad-line|skip")
# --quiet keeps the summary when a line was skipped
bn_rel(skip_quiet 0 "^[^\n]*mixed\\.log:4: [^\n]*\n.*borenav replay: input [^ ]*mixed\\.log: 16 lines = 7 samples used [^\n]* 6 skipped"
       "replay|${B}/mixed.log|${S}|--on-bad-line|skip|--quiet")
bn_rel(skip_time 0 "mixed_time\\.log: 6 lines = 4 samples used \\+ 0 comment/blank \\+ 2 skipped \\(2 time not increasing from line 3\\) \\+ 0 rejected"
       "replay|${B}/mixed_time.log|${S}|--time-column|--on-bad-line|skip")
bn_rel(skip_overlong 0 "overlong\\.log: 3 lines = 2 samples used \\+ 0 comment/blank \\+ 1 skipped \\(1 line too long from line 2\\)"
       "replay|${bn_rel_dir}/overlong.log|${S}|--on-bad-line|skip")
bn_rel(skip_all_bad 1 "all_bad\\.log: no samples in the log\nborenav replay: input [^ ]*all_bad\\.log: 2 lines = 0 samples used \\+ 0 comment/blank \\+ 2 skipped"
       "replay|${B}/all_bad.log|${S}|--on-bad-line|skip")
bn_rel(skip_bad_value 2 "--on-bad-line: 'ignore' is not error or skip" "replay|${B}/mixed.log|${S}|--on-bad-line|ignore")

# --- the tables of replay: depth log, height profile, schedule, stations
set(D "replay|${bn_rel_log}|${S}|--depth")
bn_rel(depth_text 1 "depth_text\\.csv:4: column 2: 'abc' is not a finite number" "${D}|${B}/depth_text.csv")
bn_rel(depth_columns 1 "depth_columns\\.csv:3: 3 columns, the header has 2" "${D}|${B}/depth_columns.csv")
bn_rel(depth_nan 1 "depth_nan\\.csv:3: column 2: 'nan' is not finite \\(NaN or Inf\\)" "${D}|${B}/depth_nan.csv")
bn_rel(depth_time_repeat 1 "depth_time_repeat\\.csv:4: t_s = 1 does not increase \\(repeats line 3\\)" "${D}|${B}/depth_time_repeat.csv")
bn_rel(depth_time_back 1 "depth_time_back\\.csv:4: t_s = 1 does not increase \\(line 3 has 2\\)" "${D}|${B}/depth_time_back.csv")
bn_rel(depth_md_range 1 "depth_md_range\\.csv:3: md_m = 1e\\+07 is outside the valid range \\[-1000, 1e\\+05\\] m" "${D}|${B}/depth_md_range.csv")
bn_rel(depth_speed 1 "depth_speed\\.csv:3: md_m changes at 50 m/s since line 2: beyond the limit of 20 m/s" "${D}|${B}/depth_speed.csv")
bn_rel(depth_nul 1 "depth_nul\\.csv:3: control character 0x00 at byte 6" "${D}|${B}/depth_nul.csv")
bn_rel(depth_overlong 1 "overlong\\.csv:3: line longer than 65535 bytes" "${D}|${bn_rel_dir}/overlong.csv")
bn_rel(depth_header_only 1 "depth_header_only\\.csv:1: a depth log needs at least two rows" "${D}|${B}/depth_header_only.csv")
bn_rel(depth_dup_column 1 "depth_dup_col\\.csv:1: column 't_s' appears twice in the header" "${D}|${B}/depth_dup_col.csv")
# MD going back (tripping out) is legal; CRLF and no final newline accepted
bn_rel(depth_trip_crlf 0 "borenav replay: filter:" "${D}|${B}/depth_trip_crlf.csv")
bn_rel(depth_missing 3 "no_such\\.csv:0: cannot open" "${D}|${B}/no_such.csv")
bn_rel(height_range 1 "height_range\\.csv:3: h_m = 1e\\+09 is outside the valid range \\[-20000, 1e\\+05\\] m"
       "replay|${bn_rel_log}|${S}|--height-aid|${B}/height_range.csv")
bn_rel(zupt_overlap 1 "zupt_overlap\\.csv:3: intervals must be sorted and must not overlap"
       "replay|${bn_rel_log}|${S}|--zupt|${B}/zupt_overlap.csv")
bn_rel(zupt_reversed 1 "zupt_reversed\\.csv:2: t_end_s must be after t_start_s"
       "replay|${bn_rel_log}|${S}|--zupt|${B}/zupt_reversed.csv")
bn_rel(zupt_empty 1 "zupt_empty\\.csv:1: no intervals in the schedule"
       "replay|${bn_rel_log}|${S}|--zupt|${B}/zupt_empty.csv")
bn_rel(stations_repeat 1 "stations_repeat\\.csv:3: md_m = 100 does not increase \\(repeats line 2\\)"
       "replay|${bn_rel_log}|${S}|--zupt|auto|--depth|${B}/depth_trip_crlf.csv|--stations|${B}/stations_repeat.csv|--survey-out|${bn_rel_dir}/st.csv")

# --- key = value files: scenario, IMU specification, calibration
bn_rel(scenario_unknown 1 "scenario_unknown\\.scn:4: unknown key 'hold_s' \\(valid: name, lat_deg, [^)]*hold, "
       "simulate|${B}/scenario_unknown.scn")
bn_rel(scenario_nan 1 "scenario_nan\\.scn:3: 'hold': 'nan' is not a finite number" "simulate|${B}/scenario_nan.scn")
bn_rel(scenario_control 1 "scenario_bell\\.scn:2: control character 0x07 at byte 12" "simulate|${B}/scenario_bell.scn")
bn_rel(imu_negative 1 "imu_negative\\.imu:2: 'gyro\\.arw_dpsh': -0\\.07 is out of range \\(must be >= 0\\)"
       "replay|${bn_rel_log}|${S}|--zupt|auto|--imu|${B}/imu_negative.imu")
bn_rel(imu_unknown 1 "imu_unknown\\.imu:2: unknown key 'gyro\\.arw_dps' \\(the keys: docs/formats\\.md"
       "replay|${bn_rel_log}|${S}|--zupt|auto|--imu|${B}/imu_unknown.imu")
bn_rel(imu_empty 1 "imu_empty\\.imu:0: no keys" "simulate|--preset|static|--imu|${B}/imu_empty.imu")
bn_rel(calib_bias_range 1 "calib_bias_range\\.cfg:4: gyro_bias_dph: element 2 = 1000000\\.000000 is outside the valid range"
       "replay|${bn_rel_log}|${S}|--calibration|${B}/calib_bias_range.cfg")
bn_rel(calib_unknown 1 "calib_unknown\\.cfg:6: unknown key 'gyro_temp_coeff' \\(valid: format, accel_bias_mps2"
       "replay|${bn_rel_log}|${S}|--calibration|${B}/calib_unknown.cfg")
# CRLF line ends and no final newline, every key = value reader
bn_rel(scenario_crlf 0 "" "simulate|${B}/scenario_crlf.scn" "-DOUT_RE=\n0 [^\n]* 9\\.8[0-9]*\n$")
bn_rel(imu_crlf 0 "borenav replay: filter:" "replay|${bn_rel_log}|${S}|--zupt|auto|--imu|${B}/imu_crlf.imu")
bn_rel(calib_crlf 0 "sample_1hz\\.log: 1504 lines = 1500 samples used" "replay|${bn_rel_log}|${S}|--calibration|${B}/calib_crlf.cfg")
bn_rel(conditions_range 1 "conditions_range\\.csv:3: vib_x_gpp = 1e\\+06 is outside the valid range \\[0, 1000\\] g peak-to-peak"
       "simulate|--preset|static|--imu|ln200|--conditions|${B}/conditions_range.csv")
bn_rel(truth_repeat 1 "truth_repeat\\.csv:4: t_s = 1 does not increase \\(repeats line 3\\)"
       "plot|${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv|--truth|${B}/truth_repeat.csv|--kind|errors|-o|${bn_rel_dir}/t.svg")
bn_rel(truth_escape 1 "truth_escape\\.csv:3: control character 0x1b at byte 30"
       "plot|${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv|--truth|${B}/truth_escape.csv|--kind|errors|-o|${bn_rel_dir}/t.svg")
bn_rel(plan_inf 1 "plan_inf\\.csv:3: column 2: 'inf' is not finite \\(NaN or Inf\\)" "survey|--plan|${B}/plan_inf.csv")

# --- option values, every subcommand: exit 2, the option and its valid range
set(L "replay|${bn_rel_log}")
bn_rel(opt_replay_lat 2 "--lat: 91 is out of the valid range \\(-90, 90\\) deg"
       "${L}|--rate|1|--lat|91|--lon|0|--height|0|--attitude|0,0,0")
bn_rel(opt_replay_rate 2 "--rate: -1 is out of the valid range \\(0, 100000\\] Hz"
       "${L}|--rate|-1|--lat|51|--lon|0|--height|0|--attitude|0,0,0")
bn_rel(opt_replay_zupt_sigma 2 "--zupt-sigma: -0\\.1 is out of the valid range \\(0, 10\\] m/s" "${L}|${S}|--zupt|auto|--zupt-sigma|-0.1")
bn_rel(opt_replay_height_sigma 2 "--height-sigma: 0 is out of the valid range \\(0, 10000\\] m" "${L}|${S}|--height-sigma|0")
bn_rel(opt_replay_depth_sigma 2 "--depth-sigma: -1 is out of the valid range \\(0, 100\\] m" "${L}|${S}|--depth-sigma|-1")
bn_rel(opt_replay_predict 2 "--predict-rate: 0 is out of the valid range \\(0, 100000\\] Hz" "${L}|${S}|--predict-rate|0")
bn_rel(opt_replay_lever 2 "--lever-arm: \\|0,2,0\\| = 2\\.000000 m is out of the valid range \\[0, 1\\] m" "${L}|${S}|--lever-arm|0,2,0")
bn_rel(opt_replay_unknown 2 "unknown option '--zupt-sigmaa'" "${L}|${S}|--zupt-sigmaa|1")
bn_rel(opt_simulate_rate 2 "--rate: 0 is out of the valid range \\(0, 100000\\] Hz" "simulate|--preset|static|--rate|0")
bn_rel(opt_simulate_rate_inline 2 "--rate: 1e9 is out of the valid range \\(0, 100000\\] Hz" "simulate|--preset|static|--rate=1e9")
bn_rel(opt_simulate_truth_rate 2 "--truth-rate: -1 is out of the valid range \\(0, 100000\\] Hz" "simulate|--preset|static|--truth-rate|-1")
bn_rel(opt_simulate_flag_value 2 "--time-column: takes no value" "simulate|--preset|static|--time-column=1")
bn_rel(opt_allan_rate 2 "--rate: -1 is out of the valid range \\(0, 100000\\] Hz" "allan|${bn_rel_log}|--rate|-1")
bn_rel(opt_allan_rate_text 2 "--rate: 'ten' is not a finite number" "allan|${bn_rel_log}|--rate=ten")
bn_rel(opt_survey_vs 2 "--vs-azimuth: 400 is out of the valid range \\[-360, 360\\] deg"
       "survey|--plan|${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_1.csv|--vs-azimuth|400")
bn_rel(opt_survey_tie_azimuth 2 "--tie-on: inclination 0, azimuth 360: the valid ranges are \\[0, 180\\] deg and \\[0, 360\\) deg"
       "survey|--plan|${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_1.csv|--tie-on|0,0,360,0,0,0")
bn_rel(opt_calibrate_lat 2 "--lat: 100 is out of the valid range \\(-90, 90\\]"
       "calibrate|${bn_rel_log}|--rate|1|--lat|100|--height|0|-o|${bn_rel_dir}/x.cfg")
bn_rel(opt_calibrate_block 2 "--block: 0 is out of the valid range \\(0, 3600\\]"
       "calibrate|${bn_rel_log}|--rate|1|--lat|51|--height|0|--block=0|-o|${bn_rel_dir}/x.cfg")
bn_rel(opt_plot_vs 2 "--vs-azimuth: 1000 is out of the valid range \\[-360, 360\\] deg" "plot|${bn_rel_log}|--vs-azimuth|1000")
bn_rel(opt_plot_ellipse_scale 2 "--ellipse-scale: -1 is out of the valid range \\(0, 1e\\+06\\]" "plot|${bn_rel_log}|--ellipse-scale=-1")

# --- allan and calibrate read the LN-200 log with replay's limits (--imu,
# default ln200: 2 x range) and its --on-bad-line.  A static log of 20 good
# lines with one absurd gyro reading at line 11 (written here).
string(REPEAT "0 0 7.29e-5 0 0 9.81\n" 10 bn_rel_ten)
file(WRITE ${bn_rel_dir}/static_bad.log "${bn_rel_ten}0 0 50 0 0 9.81\n${bn_rel_ten}")
set(bn_rel_sb ${bn_rel_dir}/static_bad.log)
bn_rel(allan_range 1 "static_bad\\.log:11: column 3 \\(wz\\): 50 rad/s is beyond the sensor's limit of 34\\.91 rad/s \\(2 x the --imu ln200 range.*borenav allan: input [^ ]*static_bad\\.log: 11 lines = 10 samples used \\+ 0 comment/blank \\+ 0 skipped \\+ 1 rejected"
       "allan|${bn_rel_sb}|--rate|1")
bn_rel(allan_skip 0 "static_bad\\.log:11: [^\n]* \\(line skipped\\)\nborenav allan: input [^ ]*static_bad\\.log: 21 lines = 20 samples used \\+ 0 comment/blank \\+ 1 skipped \\(1 absurd magnitude from line 11\\) \\+ 0 rejected"
       "allan|${bn_rel_sb}|--rate|1|--on-bad-line|skip")
# no range, no limit: all 21 lines are samples, nothing to report
bn_rel(allan_ideal 0 "^$" "allan|${bn_rel_sb}|--rate|1|--imu|ideal")
bn_rel(allan_bad_value 2 "--on-bad-line: 'ignore' is not error or skip" "allan|${bn_rel_sb}|--rate|1|--on-bad-line|ignore")
bn_rel(allan_imu_missing 3 "cannot open" "allan|${bn_rel_sb}|--rate|1|--imu|${bn_rel_dir}/no_such.imu")
bn_rel(calibrate_range 1 "static_bad\\.log:11: column 3 \\(wz\\): 50 rad/s is beyond the sensor's limit of 34\\.91 rad/s.*borenav calibrate: input [^ ]*static_bad\\.log: 11 lines = 10 samples used \\+ 0 comment/blank \\+ 0 skipped \\+ 1 rejected"
       "calibrate|${bn_rel_sb}|--rate|1|--lat|51|--height|0|-o|${bn_rel_dir}/x.cfg")
# skipped and counted; the one-position log then cannot be calibrated (exit 1
# for that, after the summary)
bn_rel(calibrate_skip 1 "borenav calibrate: input [^ ]*static_bad\\.log: 21 lines = 20 samples used \\+ 0 comment/blank \\+ 1 skipped \\(1 absurd magnitude from line 11\\) \\+ 0 rejected"
       "calibrate|${bn_rel_sb}|--rate|1|--lat|51|--height|0|--on-bad-line|skip|-o|${bn_rel_dir}/x.cfg")
bn_rel(calibrate_bad_value 2 "--on-bad-line: 'ignore' is not error or skip"
       "calibrate|${bn_rel_sb}|--rate|1|--lat|51|--height|0|--on-bad-line|ignore|-o|${bn_rel_dir}/x.cfg")
