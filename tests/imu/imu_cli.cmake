# CLI tests of `borenav allan` (label cli) on a static log from the IMU model.
add_executable(gen_imu_static ${CMAKE_CURRENT_LIST_DIR}/gen_imu_static.cpp)
target_link_libraries(gen_imu_static PRIVATE bn_host)
target_compile_options(gen_imu_static PRIVATE ${BN_CXX_WARNINGS})

set(bn_allan_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_allan)
file(MAKE_DIRECTORY ${bn_allan_dir})
set(bn_allan_log ${bn_allan_dir}/static_10hz.log)
# 2 h at 10 Hz of the ln200 model (72000 lines)
add_test(NAME cli.allan.make_log
         COMMAND gen_imu_static ln200 7 10 7200 ${bn_allan_log})
set_tests_properties(cli.allan.make_log PROPERTIES LABELS cli FIXTURES_SETUP allan_log)

function(bn_allan_expect name rc err_re out_re args)
  add_test(NAME cli.allan.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=allan|${args}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" "-DOUT_RE=${out_re}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
  set_tests_properties(cli.allan.${name} PROPERTIES LABELS cli FIXTURES_REQUIRED allan_log)
endfunction()

# the readings: ARW 0.07 deg/sqrt(h) and VRW 0.07 m/s/sqrt(h) at tau = 1 s
# (the regex accepts 0.060-0.079, about 14 %: expect.cmake splits on '|', so
# no alternation; tests/accuracy checks within 10 %)
bn_allan_expect(readings 0 ".*"
  "wx +[-0-9.e+]+ deg/h +0\\.0[67][0-9]* deg/sqrt\\(h\\) \\(1s\\)|fz +[-0-9.e+]+ m/s\\^2 +0\\.0[67][0-9]* m/s/sqrt\\(h\\)"
  "${bn_allan_log}|--rate|10|--increments|-o|${bn_allan_dir}/adev.csv|--svg|${bn_allan_dir}/adev.svg")
# files written by the run above
add_test(NAME cli.allan.table_written COMMAND ${CMAKE_COMMAND} -E cat ${bn_allan_dir}/adev.csv)
set_tests_properties(cli.allan.table_written PROPERTIES LABELS cli DEPENDS cli.allan.readings
  FIXTURES_REQUIRED allan_log
  PASS_REGULAR_EXPRESSION "^tau_s,m,clusters,adev_wx_dph,adev_wy_dph,adev_wz_dph,adev_fx_ug,adev_fy_ug,adev_fz_ug\n0\\.100000,1,")
add_test(NAME cli.allan.svg_written COMMAND ${CMAKE_COMMAND} -E cat ${bn_allan_dir}/adev.svg)
set_tests_properties(cli.allan.svg_written PROPERTIES LABELS cli DEPENDS cli.allan.readings
  FIXTURES_REQUIRED allan_log
  PASS_REGULAR_EXPRESSION "^<\\?xml[^\n]*\n<svg .*Allan deviation \\(deg/h\\).*<polyline.*Allan deviation \\(ug\\).*</svg>")
# usage and data errors
file(WRITE ${bn_allan_dir}/bad.log "0 0 1e-5 0 0 0.98\n0 0 1e-5 0 zero 0.98\n")
bn_allan_expect(no_rate 2 "--rate is required" ".*" "${bn_allan_log}")
bn_allan_expect(bad_line 1 "bad\\.log:2: " ".*" "${bn_allan_dir}/bad.log|--rate|10")
file(WRITE ${bn_allan_dir}/short.log "0 0 1e-5 0 0 0.98\n0 0 1e-5 0 0 0.98\n")
bn_allan_expect(too_short 1 "too few" ".*" "${bn_allan_dir}/short.log|--rate|10")
bn_allan_expect(missing 3 "nonexistent\\.log:0: cannot open" ".*" "${bn_allan_dir}/nonexistent.log|--rate|10")

add_executable(updown_check ${CMAKE_CURRENT_LIST_DIR}/updown_check.cpp)
target_link_libraries(updown_check PRIVATE bn_host)
target_compile_options(updown_check PRIVATE ${BN_CXX_WARNINGS})

add_executable(log_compare ${CMAKE_CURRENT_LIST_DIR}/log_compare.cpp)
target_compile_options(log_compare PRIVATE ${BN_CXX_WARNINGS})
