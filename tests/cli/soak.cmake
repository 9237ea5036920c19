# Soak (label soak, issue 11): 10 hours of simulated 400 Hz LN-200 data at
# rest (14.4 M samples) streamed `borenav simulate -o - | borenav replay -`
# through a FIFO, with the filter and the well case's aids (ZUPT from the
# detector, along-hole speed from a depth log, the borehole constraint)
# plus the height aid; tests/cli/scripts/soak.sh samples the replay's VmRSS
# from /proc once a second.  Bounds (docs/reliability.md has the measured
# figures): memory growth after the first 5 % of the run <= 1024 kB (the
# replay holds fixed buffers: nothing may grow with the log); every output
# cell finite; worst horizontal error against the truth <= 0.1 m and at the
# end <= 0.1 m (measured in double: worst 0.01 m, end below 5 mm, azimuth
# 0.079 deg; memory 4884 kB from 5 % of the run to its end, 0 kB growth);
# every sigma finite and positive.  The float build runs it too; .ci/run
# then holds the float trajectory against the double one (phase soak).
# Not in the README's test command (about a minute of CPU per build even
# unloaded): the test preset leaves it out, .ci/run runs it.
set(bn_soak_dir ${CMAKE_CURRENT_BINARY_DIR}/soak)
add_test(NAME soak.stream_10h_400hz
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/scripts/soak.sh $<TARGET_FILE:borenav_cli>
                 $<TARGET_FILE:traj_error> ${bn_soak_dir} 10 0.1 0.1 1024)
set_tests_properties(soak.stream_10h_400hz PROPERTIES LABELS soak TIMEOUT 1500)
