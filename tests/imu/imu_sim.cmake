# borenav simulate with the IMU error model (--imu ln200|FILE, --seed,
# --conditions): determinism, the six-position set through the thesis's
# formulas, bad specifications and schedules (label cli).
set(bn_isim_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate_imu)
file(MAKE_DIRECTORY ${bn_isim_dir})

function(bn_isim_expect name rc err_re args)
  set(out ${bn_isim_dir}/${name}.log)
  add_test(NAME cli.simulate.imu_${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=simulate|${args}|-o|${out}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" -DNO_FILE=${out} -DPRE_CLEAN=${out}
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
  set_tests_properties(cli.simulate.imu_${name} PROPERTIES LABELS cli)
endfunction()

file(WRITE ${bn_isim_dir}/bad_key.imu "base = ln200\n# a typo\ngyro.arw = 0.1\n")
file(WRITE ${bn_isim_dir}/drops.imu "board.drop = on\nboard.drop_rate = 0.01\n")
file(WRITE ${bn_isim_dir}/bad_sched.csv "t_s,vib_x_gpp\n0,1\n0,2\n")
bn_isim_expect(bad_spec 1 "bad_key\\.imu:3: unknown key 'gyro\\.arw'"
               "--preset|static|--imu|${bn_isim_dir}/bad_key.imu")
bn_isim_expect(missing_spec 3 "nothere\\.imu:0: cannot open"
               "--preset|static|--imu|${bn_isim_dir}/nothere.imu")
bn_isim_expect(bad_schedule 1 "bad_sched\\.csv:3: t_s does not increase"
               "--preset|static|--imu|ln200|--conditions|${bn_isim_dir}/bad_sched.csv")
bn_isim_expect(drops_need_time 2 "give --time-column"
               "--preset|rotary|--imu|${bn_isim_dir}/drops.imu")

# same seed: the same bytes; another seed: another log (2 min, vibrating
# half the time, so that every term draws)
file(WRITE ${bn_isim_dir}/short.scn "lat_deg = 51\nlon_deg = -114\nh_m = 1000\nrate_hz = 400\nlog_rate_hz = 1\nhold = 120\n")
file(WRITE ${bn_isim_dir}/short_vib.csv "t_s,vib_x_gpp,vib_y_gpp,vib_z_gpp,temp_degc\n0,0,0,0,22\n60,6,6,20,40\n")
add_test(NAME cli.simulate.imu_same_seed
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DDIR=${bn_isim_dir}
                 -DSCN=${bn_isim_dir}/short.scn -DCOND=${bn_isim_dir}/short_vib.csv
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/same_seed.cmake)
set_tests_properties(cli.simulate.imu_same_seed PROPERTIES LABELS cli)

# the six-position set (data/imu/six_position.scn, 2.2 h at 400 Hz written
# at 1 Hz) through the thesis's up/down formulas: biases and scale factors
# within the 4-sd noise bounds of 20-minute holds
add_test(NAME cli.simulate.imu_six_position
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCHECK=$<TARGET_FILE:updown_check>
                 -DSCN=${PROJECT_SOURCE_DIR}/data/imu/six_position.scn -DDIR=${bn_isim_dir}
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/six_position.cmake)
# (25 s: 3.2 million sensor samples through the simulator and the model)
set_tests_properties(cli.simulate.imu_six_position PROPERTIES LABELS "cli;accuracy")
