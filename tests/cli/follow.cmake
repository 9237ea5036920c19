# borenav replay --follow (cli/follow_input.*): a log that grows while the
# replay runs.  scripts/follow.sh appends the error-free well
# data/sim/well_1hz.log (3840 samples, 1 Hz) to an empty file in 8 chunks,
# 1 s apart, while `replay --follow --follow-idle 3` navigates it with
# ZUPT, depth, borehole constraint and stations, and checks:
#  - after each chunk, the output has exactly one row per sample appended.
#    The wait is 1 s: the replay looks at the file every 0.05 s and
#    navigates a chunk in about 10 ms here (measured latency, docs/cli.md:
#    median 43 ms, largest 75 ms), so 1 s is 13x the largest and leaves
#    room for a loaded machine without hiding a replay that waits for the
#    end (which would show no new row at all);
#  - at the end (the idle limit), the trajectory and the station listing
#    are byte for byte those of a replay of the complete file: following
#    changes when rows are written, never what;
#  - the same through a pipe, with rows out while the writer pauses;
#  - a log truncated under the replay stops it with exit 1 and a reason;
#  - SIGINT ends a follow that has no idle limit: exit 0, a row for every
#    sample read, the station listing written;
#  - --follow with --smooth, and --follow-idle without --follow: exit 2.
# Needs a POSIX sh, sed, cmp (coreutils/diffutils); about 15 s.
add_test(NAME cli.replay.follow
         COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/scripts/follow.sh $<TARGET_FILE:borenav_cli>
                 ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/follow)
set_tests_properties(cli.replay.follow PROPERTIES LABELS cli TIMEOUT 120
                     FAIL_REGULAR_EXPRESSION "FAIL:")
