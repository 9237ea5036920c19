# CLI tests of `borenav replay` (label cli), plus the links of the log
# reader's unit test and parse benchmark to bn_host.
target_link_libraries(test_ln200_log PRIVATE bn_host)
target_link_libraries(test_local_frame PRIVATE bn_host)
# bench_parse is defined after the area .cmake files are read (tests/CMakeLists.txt),
# so its link to bn_host is deferred to the end of the directory.
cmake_language(DEFER CALL target_link_libraries bench_parse PRIVATE bn_host)

set(bn_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_replay)
file(MAKE_DIRECTORY ${bn_cli_dir})
set(bn_sample_log ${PROJECT_SOURCE_DIR}/data/sample_1hz.log)
set(bn_start "--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|2,-1.5,30")

# One bad log per class of bad line.  Two good lines first where the class
# allows, so the failure is mid-stream: the run must still leave no output.
set(good "0 0 7.29e-5 0 0 9.81\n1e-6 0 7.29e-5 0 0 9.81\n")
set(tgood "1 0 0 7.29e-5 0 0 9.81\n2 1e-6 0 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_cli_dir}/columns.log "# five numbers on line 4\n${good}0 0 7.29e-5 0 9.81\n")
file(WRITE ${bn_cli_dir}/text.log "${good}\n0 0 7.29e-5 0 zero 9.81\n")
file(WRITE ${bn_cli_dir}/nan.log "${good}0 NaN 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_cli_dir}/inf.log "${good}0 0 7.29e-5 0 0 inf\n")
file(WRITE ${bn_cli_dir}/repeat.log "${tgood}2 0 0 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_cli_dir}/backwards.log "${tgood}1.5 0 0 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_cli_dir}/empty.log "# only a comment\n\n")
file(WRITE ${bn_cli_dir}/gap.log "${tgood}5 0 0 7.29e-5 0 0 9.81\n")

# name, exit code, stderr regex, the rest: '|'-separated arguments after `replay`
function(bn_replay_expect name rc err_re args)
  set(out ${bn_cli_dir}/${name}.csv)
  add_test(NAME cli.replay.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=replay|${args}|-o|${out}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" -DNO_FILE=${out} -DPRE_CLEAN=${out}
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
  set_tests_properties(cli.replay.${name} PROPERTIES LABELS cli)
endfunction()

# bad log lines: exit 1 (EXIT_DATA), "file:line: reason", no output file
bn_replay_expect(columns 1 "columns\\.log:4: expected 6 numbers \\(wx wy wz fx fy fz\\), found 5"
                 "${bn_cli_dir}/columns.log|${bn_start}")
bn_replay_expect(text 1 "text\\.log:4: column 5 \\(fy\\): 'zero' is not a number"
                 "${bn_cli_dir}/text.log|${bn_start}")
bn_replay_expect(nan 1 "nan\\.log:3: column 2 \\(wy\\): 'NaN' is not finite"
                 "${bn_cli_dir}/nan.log|${bn_start}")
bn_replay_expect(inf 1 "inf\\.log:3: column 6 \\(fz\\): 'inf' is not finite"
                 "${bn_cli_dir}/inf.log|${bn_start}")
bn_replay_expect(time_repeated 1 "repeat\\.log:3: time t_s = 2 does not increase \\(repeats line 2\\)"
                 "${bn_cli_dir}/repeat.log|${bn_start}|--time-column")
bn_replay_expect(time_backwards 1 "backwards\\.log:3: time t_s = 1\\.5 does not increase \\(line 2 has 2\\)"
                 "${bn_cli_dir}/backwards.log|${bn_start}|--time-column")
bn_replay_expect(time_column_missing 1 "sample_1hz\\.log:5: expected 7 numbers \\(t_s wx"
                 "${bn_sample_log}|${bn_start}|--time-column")
bn_replay_expect(empty 1 "empty\\.log: no samples in the log"
                 "${bn_cli_dir}/empty.log|${bn_start}")
bn_replay_expect(missing_file 3 "cannot open '[^']*no_such\\.log'"
                 "${bn_cli_dir}/no_such.log|${bn_start}")

# bad usage and option values: exit 2 (EXIT_USAGE) with the valid range
bn_replay_expect(rate_zero 2 "--rate: 0 is out of the valid range \\(0, 100000\\] Hz"
                 "${bn_sample_log}|--rate|0|--lat|51|--lon|-114|--height|0|--attitude|0,0,0")
bn_replay_expect(rate_text 2 "--rate: 'fast' is not a finite number"
                 "${bn_sample_log}|--rate|fast|--lat|51|--lon|-114|--height|0|--attitude|0,0,0")
bn_replay_expect(lat_range 2 "--lat: 90 is out of the valid range \\(-90, 90\\) deg"
                 "${bn_sample_log}|--rate|1|--lat|90|--lon|-114|--height|0|--attitude|0,0,0")
bn_replay_expect(lon_range 2 "--lon: 200 is out of the valid range \\[-180, 180\\] deg"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|200|--height|0|--attitude|0,0,0")
bn_replay_expect(height_range 2 "--height: 1e6 is out of the valid range \\[-20000, 100000\\] m"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|1e6|--attitude|0,0,0")
bn_replay_expect(start_sigma_range 2 "--start-sigma: 0 is out of the valid range \\(0, 10000\\] m"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|0|--attitude|0,0,0|--start-sigma|0")
bn_replay_expect(attitude_count 2 "--attitude: '1,2' is not PITCH,ROLL,AZIMUTH"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|0|--attitude|1,2")
bn_replay_expect(azimuth_range 2 "--attitude azimuth: 360 is out of the valid range \\[0, 360\\) deg"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|0|--attitude|0,0,360")
bn_replay_expect(pitch_range 2 "--attitude pitch: 91 is out of the valid range \\[-90, 90\\] deg"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|0|--attitude|91,0,0")
bn_replay_expect(output_rate 2 "--output-rate: 0\\.3 Hz is out of the valid range: \\(0, 1\\] Hz with 1 / HZ a whole number"
                 "${bn_sample_log}|${bn_start}|--output-rate|0.3")
bn_replay_expect(missing_option 2 "--attitude is required"
                 "${bn_sample_log}|--rate|1|--lat|51|--lon|-114|--height|0")
bn_replay_expect(unknown_option 2 "unknown option '--fast'" "${bn_sample_log}|${bn_start}|--fast")
bn_replay_expect(no_log 2 "no LOG given" "${bn_start}")

# a time gap is not an error: exit 0, a warning naming the line
add_test(NAME cli.replay.time_gap
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_cli_dir}/gap.log|${bn_start}|--time-column" -DWANT_RC=0
                 "-DERR_RE=gap\\.log:3: warning: time gap of 3 s" "-DOUT_RE=5\\.000000,[0-9]"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
set_tests_properties(cli.replay.time_gap PROPERTIES LABELS cli)

# a bad line read from stdin is reported as stdin:LINE
add_test(NAME cli.replay.stdin_error
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|-|${bn_start}" -DSTDIN=${bn_cli_dir}/nan.log -DWANT_RC=1
                 "-DERR_RE=^stdin:3: column 2 \\(wy\\): 'NaN' is not finite"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
set_tests_properties(cli.replay.stdin_error PROPERTIES LABELS cli)

# --help documents every option with its unit, exit 0
add_test(NAME cli.replay.help
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=replay|--help" -DWANT_RC=0
                 "-DOUT_RE=--rate HZ +sample rate.*\\(Hz\\)|--lat DEG .*\\(deg\\)|--lon DEG .*\\(deg|--height M .*\\(m\\)|--attitude P,R,A .*\\(deg|--time-column .*\\(s\\)|--increments .*\\(rad, m/s per sample\\)|--hold-height|--first-order|--no-coning|--no-sculling|--output-rate HZ .*\\(Hz\\)|-o FILE|Exit: 0 ok, 1 bad log line, 2 bad usage"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect.cmake)
set_tests_properties(cli.replay.help PROPERTIES LABELS cli)

# stdin and file input give byte-identical output (rate form, and the
# increment + time-column form of the same motion)
add_test(NAME cli.replay.stdin_equals_file
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DLOG=${bn_sample_log}
                 "-DARGS=${bn_start}" -DDIR=${bn_cli_dir} -P ${CMAKE_CURRENT_LIST_DIR}/scripts/same_output.cmake)
set_tests_properties(cli.replay.stdin_equals_file PROPERTIES LABELS cli)
