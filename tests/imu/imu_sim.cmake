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
bn_isim_expect(bad_schedule 1 "bad_sched\\.csv:3: t_s = [^ ]* does not increase"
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

# ---- the datasets in data/imu ----------------------------------------------
# `cmake --build B --target imu-data` regenerates them (data/README.md,
# "Datasets with LN-200 errors"); commit a regeneration only with its reason.
# The tests below regenerate each log in the build tree and compare it with
# the committed one within 2 LSB per 1 s sample (gyro 2 x 2^-19 rad/s, accel
# 2 x 2^-14 m/s^2): on this build they are byte-identical; on another libm
# an `exp` or `sin` rounded differently may flip a quantization step.
# name|scenario|seed|extra options (';'-free, '|'-separated)
set(bn_imu_data ${PROJECT_SOURCE_DIR}/data/imu)
set(bn_imu_sets
  "six_position_ln200_1hz|${bn_imu_data}/six_position.scn|2026|--time-column|--truth-rate|0.2|--truth|TRUTH"
  "vibration_test_ln200_1hz|${bn_imu_data}/vibration_test.scn|2027|--time-column|--conditions|${bn_imu_data}/vibration_test.conditions.csv|--truth|TRUTH"
  "well_ln200_1hz|${PROJECT_SOURCE_DIR}/data/sim/well.scn|2028")
set(bn_imu_regen "")
foreach(ds IN LISTS bn_imu_sets)
  string(REPLACE "|" ";" f "${ds}")
  list(POP_FRONT f nm scn seed)
  set(regen_args ${f})
  list(TRANSFORM regen_args REPLACE "^TRUTH$" "${bn_imu_data}/${nm}_truth.csv")
  set(test_args ${f})
  list(TRANSFORM test_args REPLACE "^TRUTH$" "${bn_isim_dir}/${nm}_truth.csv")
  list(APPEND bn_imu_regen COMMAND borenav_cli simulate ${scn} --imu ln200 --seed ${seed}
       -o ${bn_imu_data}/${nm}.log ${regen_args})
  set(ncol 6)
  if("--time-column" IN_LIST f)
    set(ncol 7)
  endif()
  string(REPLACE ";" "|" targs "${test_args}")
  add_test(NAME cli.simulate.imu_data_${nm}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:log_compare>
                   -DSCN=${scn} -DSEED=${seed} "-DARGS=${targs}" -DNCOL=${ncol}
                   -DGOT=${bn_isim_dir}/${nm}.log -DWANT=${bn_imu_data}/${nm}.log
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/imu_data.cmake)
  set_tests_properties(cli.simulate.imu_data_${nm} PROPERTIES LABELS "cli;accuracy")
endforeach()
add_custom_target(imu-data ${bn_imu_regen}
                  COMMENT "regenerating data/imu (LN-200 errors) from its scenario files" VERBATIM)
