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
                 "$<TARGET_FILE:gen_positions> -o six.log && $<TARGET_FILE:gen_positions> --ups z,-z -o two.log && $<TARGET_FILE:gen_positions> --rotating -o rotating.log")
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
