# CLI habits shared by the subcommands (label cli): help topics, the progress
# display (terminal only, --quiet, BORENAV_PROGRESS), '-' for stdin/stdout
# so subcommands compose, many logs in parallel (docs/cli.md).
find_program(BN_BASH bash)
set(bn_h ${CMAKE_CURRENT_BINARY_DIR}/cli_habits)
set(bn_expect ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
set(bn_log ${PROJECT_SOURCE_DIR}/data/sample_1hz.log)
set(bn_st "--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|2,-1.5,30|--hold-height")

function(bn_habit name)
  cmake_parse_arguments(H "" "RC;ERR_RE;OUT_RE;CMD;STDIN" "ARGS" ${ARGN})
  if(NOT H_CMD)
    set(H_CMD $<TARGET_FILE:borenav_cli>)
  endif()
  list(JOIN H_ARGS "|" a)
  set(extra "")
  if(DEFINED H_ERR_RE)
    list(APPEND extra "-DERR_RE=${H_ERR_RE}")
  endif()
  if(DEFINED H_STDIN)
    list(APPEND extra "-DSTDIN=${H_STDIN}")
  endif()
  if(DEFINED H_OUT_RE)
    list(APPEND extra "-DOUT_RE=${H_OUT_RE}")
  endif()
  add_test(NAME cli.habits.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${H_CMD} "-DARGS=${a}" -DWANT_RC=${H_RC} ${extra}
                   -P ${bn_expect})
  set_tests_properties(cli.habits.${name} PROPERTIES LABELS cli)
endfunction()

# borenav help TOPIC
bn_habit(help_list RC 0 ARGS help OUT_RE "topics|exit-codes|parallel")
bn_habit(help_topic RC 0 ARGS help exit-codes OUT_RE "2  EXIT_USAGE")
bn_habit(help_command RC 0 ARGS help replay OUT_RE "^usage: borenav replay")
bn_habit(help_unknown RC 2 ARGS help nope ERR_RE "borenav help: no command or topic 'nope'")
bn_habit(version RC 0 ARGS --version OUT_RE "^borenav [0-9]+\\.[0-9]+\\.[0-9]+")

# progress: never when stderr is not a terminal (as here), forced by
# BORENAV_PROGRESS=1, silenced by --quiet
set(fin "100\\.0 %, 1500 samples, [0-9.]+ ([kM] )?samples/s, 0:[0-9][0-9] elapsed")
bn_habit(progress_off_not_tty RC 0 ARGS replay ${bn_log} ${bn_st} -o ${bn_h}_a.csv
         ERR_RE "^borenav replay: input [^\n]*\nborenav replay: 1500 samples, 1501 rows written to [^\n]*\n$")
bn_habit(progress_forced RC 0 CMD ${CMAKE_COMMAND}
         ARGS -E env BORENAV_PROGRESS=1 $<TARGET_FILE:borenav_cli> replay ${bn_log} ${bn_st}
              -o ${bn_h}_b.csv ERR_RE "\rborenav replay: ${fin}")
bn_habit(progress_quiet RC 0 CMD ${CMAKE_COMMAND}
         ARGS -E env BORENAV_PROGRESS=1 $<TARGET_FILE:borenav_cli> replay ${bn_log} ${bn_st}
              --quiet -o ${bn_h}_c.csv ERR_RE "^borenav replay: 1500 samples, 1501 rows written to [^\n]*\n$")
add_test(NAME cli.habits.progress_tty
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=replay|${bn_log}|${bn_st}"
                 "-DWANT_RE=borenav replay: ${fin}" -P ${CMAKE_CURRENT_LIST_DIR}/scripts/tty.cmake)
add_test(NAME cli.habits.progress_tty_quiet
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=replay|${bn_log}|${bn_st}|--quiet"
                 "-DNOT_RE=elapsed" -P ${CMAKE_CURRENT_LIST_DIR}/scripts/tty.cmake)
set_tests_properties(cli.habits.progress_tty cli.habits.progress_tty_quiet PROPERTIES LABELS cli
                     SKIP_REGULAR_EXPRESSION "SKIP: script")

if(BN_BASH)
  add_test(NAME cli.habits.parallel
           COMMAND ${BN_BASH} ${CMAKE_CURRENT_LIST_DIR}/scripts/parallel.sh $<TARGET_FILE:borenav_cli>
                   ${PROJECT_SOURCE_DIR}/data ${bn_h}/parallel)
  add_test(NAME cli.habits.pipes
           COMMAND ${BN_BASH} ${CMAKE_CURRENT_LIST_DIR}/scripts/pipes.sh $<TARGET_FILE:borenav_cli>
                   ${PROJECT_SOURCE_DIR} ${bn_h}/pipes)
  set_tests_properties(cli.habits.parallel cli.habits.pipes PROPERTIES LABELS cli)
endif()

# the manual page names every subcommand and help topic
add_test(NAME cli.habits.man_page
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DMAN=${PROJECT_SOURCE_DIR}/docs/borenav.1
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/man_page.cmake)
set_tests_properties(cli.habits.man_page PROPERTIES LABELS cli)
