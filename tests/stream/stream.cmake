# Sensor-stream faults on simulated data where the truth is known
# (docs/reliability.md "The sensor stream"), label accuracy.  Each test
# simulates tests/stream/stream.scn (400 Hz LN-200, 60 s at rest, two
# 10 deg/s turns with holds; 2.5 min, seed 5) with one acquisition-board
# fault, replays it aided (ZUPT + height) and requires:
#  - the guard's count of that fault = the simulator's count of what it
#    injected, within TOL, and every other fault class within FA of the
#    truth (no false alarms of another kind);
#  - bounds on the trajectory error (traj_error's named bounds), and with the guard's
#    action switched off, the error beyond a bound (the action's effect).
# Bounds from the measured double/float values (docs/reliability.md) with
# margin; each is at least 3x from the value the other run gives, so a
# guard that does nothing fails.
set(bn_stream_dir ${CMAKE_CURRENT_BINARY_DIR}/stream)
file(MAKE_DIRECTORY ${bn_stream_dir})
function(bn_stream_test name imu rpimu kind tol fa bounds offarg offbounds)
  set(extra ${ARGN})
  add_test(NAME accuracy.stream_${name}
           COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DERR=$<TARGET_FILE:traj_error>
                   -DSCN=${CMAKE_CURRENT_FUNCTION_LIST_DIR}/stream.scn -DDIR=${bn_stream_dir}
                   -DNAME=${name} -DIMU=${imu} -DRPIMU=${rpimu} -DSEED=5 -DKIND=${kind}
                   -DTOL=${tol} -DFA=${fa} "-DBOUNDS=${bounds}" "-DOFFARG=${offarg}"
                   "-DOFFBOUNDS=${offbounds}" ${extra}
                   -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/scripts/fault_run.cmake)
  set_tests_properties(accuracy.stream_${name} PROPERTIES LABELS accuracy TIMEOUT 300)
endfunction()
set(d ${CMAKE_CURRENT_LIST_DIR})
# spikes: 20 deg/s and 20 m/s^2 on one channel, rate 1e-3 per sample
bn_stream_test(spiky ${d}/spiky.imu ln200 spike 1 1 "max_h<=0.3|end_h<=0.08|max_az<=0.5"
               --no-spike-filter "max_az>=1.5|end_h>=0.1")
# dropped samples, rate 1e-3 per sample: every lost sample is counted
bn_stream_test(gappy ${d}/gappy.imu ln200 drop 0 1 "max_h<=0.3|max_up<=0.05"
               --no-gap-fill "max_up>=0.3")
# gyros saturating at 5 deg/s in 10 deg/s turns (the edge: within 1.5 LSB
# of the range counts as clipped, about 0.2 % more samples); the clips lose
# the attitude, re-aligned at the holds (bn_nav.h): the azimuth error stays
# within 3 of its own sigmas on every row (measured 1.99 at the first
# re-alignment; before the re-alignment, 20 deg against 0.05 deg: 400)
bn_stream_test(saturating ${d}/saturating.imu ${d}/saturating.imu sat 20 1 "end_h>=1|max_az_z<=3" "" "")
# a channel frozen for 0.5 s, rate 2e-4 per sample
bn_stream_test(stuck ${d}/stuck.imu ln200 stuck 0 1 "max_h<=0.3|end_h<=0.08" "" "")
# false alarms under vibration: the thesis's vibration test (five 2-min
# vibrations at 6/6/20 g p-p, 30 min) at 400 Hz, no fault injected: the
# spike test raised 28 false spikes (seed 2027) and 30 (seed 5, this test) in 2.4e5 vibrating samples x 6 channels
# (measured; bound 60), no other class any
bn_stream_test(vibration ln200 ln200 spike 60 0 "max_up<=0.05" "" ""
               "-DSCN=${PROJECT_SOURCE_DIR}/data/imu/vibration_test.scn" -DCLEAN=1
               "-DSIMARGS=--rate|400|--truth-rate|10|--conditions|${PROJECT_SOURCE_DIR}/data/imu/vibration_test.conditions.csv"
               "-DRPARGS=--output-rate|10")

# The CLI side (label cli): a gap shows as flag 64 in the row after it and
# in the summary; an interval under half a nominal one, or over 1000, is
# refused as file:line with exit 1 (data error) before any output row of it.
set(bn_sg_start --time-column|--rate|1|--lat|51|--lon|-114|--height|0|--attitude|0,0,0)
set(bn_sg_rest "0 0 7.29e-5 0 0 9.81\n")
file(WRITE ${bn_stream_dir}/gap.log "1 ${bn_sg_rest}2 ${bn_sg_rest}5 ${bn_sg_rest}6 ${bn_sg_rest}")
file(WRITE ${bn_stream_dir}/short_dt.log "1 ${bn_sg_rest}2 ${bn_sg_rest}2.3 ${bn_sg_rest}3 ${bn_sg_rest}")
file(WRITE ${bn_stream_dir}/long_dt.log "1 ${bn_sg_rest}2 ${bn_sg_rest}1003 ${bn_sg_rest}")
set(bn_sg_expect ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
add_test(NAME cli.stream.gap_flag
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_stream_dir}/gap.log|${bn_sg_start}|--height-aid|0" -DWANT_RC=0
                 "-DERR_RE=sensor stream: 1 gaps \\(2 samples lost, bridged and inflated\\)"
                 "-DOUT_RE=,flags\n|\n5\\.000000,[^\n]*,64\n6\\.000000,[^\n]*,0\n"
                 -P ${bn_sg_expect})
add_test(NAME cli.stream.short_interval
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_stream_dir}/short_dt.log|${bn_sg_start}" -DWANT_RC=1
                 "-DERR_RE=short_dt\\.log:3: interval dt = 0\\.3 s is shorter than 0\\.5 nominal intervals"
                 -P ${bn_sg_expect})
add_test(NAME cli.stream.long_interval
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=replay|${bn_stream_dir}/long_dt.log|${bn_sg_start}" -DWANT_RC=1
                 "-DERR_RE=long_dt\\.log:3: interval dt = 1001 s is longer than 1000 s"
                 -P ${bn_sg_expect})
set_tests_properties(cli.stream.gap_flag cli.stream.short_interval cli.stream.long_interval
                     PROPERTIES LABELS cli)
