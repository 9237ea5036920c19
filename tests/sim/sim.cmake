# Simulator tests (borenav simulate): the unit and accuracy tests that link
# the host library, and CLI tests of the subcommand.
target_link_libraries(test_sim_coning PRIVATE bn_host)
target_link_libraries(test_sim_nav PRIVATE bn_host)

add_executable(truth_compare ${CMAKE_CURRENT_LIST_DIR}/truth_compare.cpp)
target_link_libraries(truth_compare PRIVATE bn_host)
target_compile_options(truth_compare PRIVATE ${BN_CXX_WARNINGS})

set(bn_sim_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_simulate)
file(MAKE_DIRECTORY ${bn_sim_dir})

# ---- simulate | replay against the truth (label cli) -----------------------
# The same comparison as tests/accuracy/test_sim_nav.cpp, through the files:
# the log as printed (%.17g, exact), the replay's own reader and output, the
# truth CSV.  On top of the in-process errors, the replay starts from the
# truth's printed first row: attitude to 5e-8 deg (8.7e-10 rad, whose tilt
# moves a 20-minute run by g tilt t^2/2 = 6 mm), position to 11 um.
# name, simulate args, replay args, tolerances
function(bn_sim_replay name sim_args replay_args tols)
  add_test(NAME cli.simulate.replay_${name}
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:truth_compare>
                   -DDIR=${bn_sim_dir} -DNAME=${name} "-DSIM_ARGS=${sim_args}"
                   "-DREPLAY_ARGS=${replay_args}" "-DTOLS=${tols}"
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/sim_replay.cmake)
  set_tests_properties(cli.simulate.replay_${name} PROPERTIES LABELS cli)
endfunction()
if(BORENAV_REAL_FLOAT)
  # float: the in-process limits of test_sim_nav (float) plus the start rounding
  set(bn_t_static "east_m=1|north_m=1|up_m=1|ve_mps=2e-3|vn_mps=2e-3|vu_mps=2e-3|pitch_deg=3e-4|roll_deg=3e-4|azimuth_deg=3e-4")
  set(bn_t_lab "east_m=1|north_m=1|up_m=1|ve_mps=1e-2|vn_mps=1e-2|vu_mps=1e-2|pitch_deg=6e-4|roll_deg=6e-4|azimuth_deg=6e-4")
  set(bn_t_rotary "east_m=3e-3|north_m=3e-3|up_m=3e-3|ve_mps=4e-4|vn_mps=4e-4|vu_mps=4e-4|pitch_deg=2e-3|roll_deg=2e-3|azimuth_deg=2e-3")
else()
  # double: at rest the presets' start values are exact decimals, so nothing
  # is rounded at the start; measured 0 at the printed resolution (0.1 mm,
  # 1e-6 m/s, 1e-7 deg); limits 10, 2 and 2 printed units
  set(bn_t_static "east_m=1e-3|north_m=1e-3|up_m=1e-3|ve_mps=2e-6|vn_mps=2e-6|vu_mps=2e-6|pitch_deg=2e-7|roll_deg=2e-7|azimuth_deg=2e-7")
  # lab at 1 Hz: 4.4 cm, 15 cm vertical, 4.9 mm/s, 6.3e-7 rad in process
  set(bn_t_lab "east_m=0.07|north_m=0.07|up_m=0.22|ve_mps=7.5e-3|vn_mps=7.5e-3|vu_mps=7.5e-3|pitch_deg=6e-5|roll_deg=6e-5|azimuth_deg=6e-5")
  # well at 1 Hz, free vertical: measured 0.31 m, 3.6 cm vertical, 1.2 mm/s, 3.3e-6 deg
  # (in process with the true height: 0.35 m, 1.2 mm/s, 7.8e-8 rad)
  set(bn_t_well "east_m=0.42|north_m=0.42|up_m=0.25|ve_mps=1.8e-3|vn_mps=1.8e-3|vu_mps=1.8e-3|pitch_deg=6e-6|roll_deg=6e-6|azimuth_deg=6e-6")
  # rotary at 400 Hz: 3.7 um, 6e-7 m/s, 2.7e-10 rad in process; the printed
  # truth (0.1 mm, 1e-6 m/s, 1e-7 deg) sets the floor
  set(bn_t_rotary "east_m=3e-4|north_m=3e-4|up_m=3e-4|ve_mps=1e-5|vn_mps=1e-5|vu_mps=1e-5|pitch_deg=1e-6|roll_deg=1e-6|azimuth_deg=1e-6")
endif()
bn_sim_replay(static "--preset|static" "--rate|1" "${bn_t_static}")
bn_sim_replay(cal_yup "--preset|cal-yup" "--rate|1" "${bn_t_static}")
bn_sim_replay(cal_zdown "--preset|cal-zdown" "--rate|1" "${bn_t_static}")
bn_sim_replay(lab "--preset|lab" "--rate|1" "${bn_t_lab}")
bn_sim_replay(lab_increments "--preset|lab|--form|increments|--time-column"
              "--rate|1|--increments|--time-column" "${bn_t_lab}")
# The well's free vertical channel: in float its rounding errors grow as
# exp(t / 570 s), 2e4-fold over the 94 minutes (measured: 477 m up, 0.84 m/s);
# replay has no true-height aiding, so the float build checks the well in
# process only (test_sim_nav, true height imposed).
if(NOT BORENAV_REAL_FLOAT)
  bn_sim_replay(well "--preset|well" "--rate|1" "${bn_t_well}")
endif()
bn_sim_replay(rotary "--preset|rotary|--time-column" "--rate|400|--increments|--time-column"
              "${bn_t_rotary}")

# ---- bad scenarios and options: message, exit code, no output left --------
set(bn_sim_ok "lat_deg = 51\nlon_deg = -114\nh_m = 1000\n")
file(WRITE ${bn_sim_dir}/unknown_key.scn "${bn_sim_ok}speed = 3\nhold = 10\n")
file(WRITE ${bn_sim_dir}/bad_number.scn "${bn_sim_ok}hold = ten\n")
file(WRITE ${bn_sim_dir}/no_plan.scn "${bn_sim_ok}drill = 100\n")
file(WRITE ${bn_sim_dir}/twice.scn "${bn_sim_ok}h_m = 3\nhold = 1\n")
file(WRITE ${bn_sim_dir}/empty.scn "${bn_sim_ok}")
file(WRITE ${bn_sim_dir}/too_fast.scn "${bn_sim_ok}station = 0, 0, 0\nstation = 100, 0, 0\nrpm = 200\ndrill = 10\n")
file(WRITE ${bn_sim_dir}/beyond_plan.scn "${bn_sim_ok}station = 0, 0, 0\nstation = 100, 10, 0\ndrill = 150\n")
file(WRITE ${bn_sim_dir}/md_back.scn "${bn_sim_ok}station = 0, 0, 0\nstation = 100, 10, 0\nstation = 90, 10, 0\nhold = 1\n")
file(WRITE ${bn_sim_dir}/rotary_1hz.scn "${bn_sim_ok}log_rate_hz = 1\nstation = 0, 0, 0\nstation = 100, 0, 0\nrpm = 60\nspin = 10\n")
function(bn_sim_expect name rc err_re args)
  set(out ${bn_sim_dir}/${name}.log)
  add_test(NAME cli.simulate.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=simulate|${args}|-o|${out}"
                   -DWANT_RC=${rc} "-DERR_RE=${err_re}" -DNO_FILE=${out} -DPRE_CLEAN=${out}
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
  set_tests_properties(cli.simulate.${name} PROPERTIES LABELS cli)
endfunction()
bn_sim_expect(unknown_key 1 "unknown_key\\.scn:4: unknown key 'speed'" "${bn_sim_dir}/unknown_key.scn")
bn_sim_expect(bad_number 1 "bad_number\\.scn:4: 'hold': 'ten' is not a finite number" "${bn_sim_dir}/bad_number.scn")
bn_sim_expect(drill_without_plan 1 "no_plan\\.scn:4: drill needs a well plan" "${bn_sim_dir}/no_plan.scn")
bn_sim_expect(key_twice 1 "twice\\.scn:4: 'h_m' given twice" "${bn_sim_dir}/twice.scn")
bn_sim_expect(empty_timeline 1 "empty\\.scn:0: empty timeline" "${bn_sim_dir}/empty.scn")
bn_sim_expect(rpm_beyond_gyro 1 "too_fast\\.scn:6: rpm 200 is beyond the gyro range" "${bn_sim_dir}/too_fast.scn")
bn_sim_expect(drill_beyond_plan 1 "beyond_plan\\.scn:6: drill: target below the plan's last station" "${bn_sim_dir}/beyond_plan.scn")
bn_sim_expect(md_not_increasing 1 "md_back\\.scn:0: well plan: station 3: measured depth does not increase" "${bn_sim_dir}/md_back.scn")
bn_sim_expect(rotary_averaged_refused 2 "rotates the tool .*sensor rate \\(400 Hz\\) only" "${bn_sim_dir}/rotary_1hz.scn")
bn_sim_expect(rotary_preset_1hz_refused 2 "rotates the tool" "--preset|rotary|--rate|1")
bn_sim_expect(missing_file 3 "no_such\\.scn:0: cannot open" "${bn_sim_dir}/no_such.scn")
bn_sim_expect(unknown_preset 2 "unknown preset 'moon'" "--preset|moon")
# --imu ln200|FILE and --seed, --conditions: tests/imu/imu_sim.cmake (the error model)
bn_sim_expect(rate_above_sensor 2 "--rate 800 Hz is above the sensor rate 400 Hz" "--preset|static|--rate|800")
bn_sim_expect(bad_seed 2 "--seed '-3': expected an unsigned integer" "--preset|static|--seed|-3")

# --help documents every option
add_test(NAME cli.simulate.help
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> "-DARGS=simulate|--help" -DWANT_RC=0
                 "-DOUT_RE=--preset NAME|--imu MODEL|--seed N|-o LOG|--rate HZ|--form F|--time-column|--truth FILE|--truth-rate HZ|--depth FILE|--depth-rate HZ|--list-presets|--print-scenario"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
set_tests_properties(cli.simulate.help PROPERTIES LABELS cli)

# deterministic: two runs give the same bytes; a preset's printed text run as
# a file gives the same log as the preset
add_test(NAME cli.simulate.deterministic
         COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:borenav_cli> -DDIR=${bn_sim_dir}
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/sim_same.cmake)
set_tests_properties(cli.simulate.deterministic PROPERTIES LABELS cli)
target_link_libraries(test_sim_plan PRIVATE bn_host)
cmake_language(DEFER CALL target_link_libraries bench_sim PRIVATE bn_host)

# ---- the datasets in data/sim ----------------------------------------------
# `cmake --build B --target sim-data` regenerates them from their scenario
# files (data/README.md); commit a regeneration only with its reason.  The
# tests below regenerate each truth in the build tree and compare it with the
# committed one at 2 units of every printed decimal, so a change of the
# simulator's motion or Earth model shows up here.
set(bn_sim_data ${PROJECT_SOURCE_DIR}/data/sim)
set(bn_sim_data_sets "static|1hz" "lab|1hz" "well|1hz" "rotary|400hz")
set(bn_regen_cmds "")
foreach(ds IN LISTS bn_sim_data_sets)
  string(REPLACE "|" ";" f "${ds}")
  list(GET f 0 nm)
  list(GET f 1 rt)
  set(base ${nm}_${rt})
  set(extra "")
  if(nm STREQUAL "well")
    set(extra --depth ${bn_sim_data}/${base}_depth.csv)
  elseif(nm STREQUAL "rotary")
    set(extra --time-column --depth ${bn_sim_data}/${base}_depth.csv)
  endif()
  list(APPEND bn_regen_cmds COMMAND borenav_cli simulate ${bn_sim_data}/${nm}.scn
       -o ${bn_sim_data}/${base}.log --truth ${bn_sim_data}/${base}_truth.csv ${extra})
  add_test(NAME cli.simulate.data_${nm}
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:truth_compare>
                   -DSCN=${bn_sim_data}/${nm}.scn -DWANT=${bn_sim_data}/${base}_truth.csv
                   -DOUT=${bn_sim_dir}/data_${base}_truth.csv
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/sim_data.cmake)
  set_tests_properties(cli.simulate.data_${nm} PROPERTIES LABELS cli)
endforeach()
add_custom_target(sim-data ${bn_regen_cmds}
                  COMMENT "regenerating data/sim from its scenario files" VERBATIM)

# a plan read from a CSV (the survey plan format): ISCWSA test well #1,
# drilled fast to 1000 m with connections; and a table without the columns
file(WRITE ${bn_sim_dir}/plan_iscwsa1.scn
     "${bn_sim_ok}log_rate_hz = 1\nplan = ${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_1.csv\nrop_mph = 900\ndrill = 1000\n")
file(WRITE ${bn_sim_dir}/plan_columns.scn
     "${bn_sim_ok}plan = ${PROJECT_SOURCE_DIR}/data/sim/well_1hz_depth.csv\nhold = 1\n")
add_test(NAME cli.simulate.plan_file
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli>
                 "-DARGS=simulate|${bn_sim_dir}/plan_iscwsa1.scn|-o|${bn_sim_dir}/plan_iscwsa1.log|--depth|-"
                 -DWANT_RC=0 "-DOUT_RE=t_s,md_m|\n[0-9.]+,1000\\.0000\n"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/scripts/expect.cmake)
set_tests_properties(cli.simulate.plan_file PROPERTIES LABELS cli)
bn_sim_expect(plan_without_columns 1 "plan_columns\\.scn:4: plan '.*well_1hz_depth\\.csv' needs the columns md_m, inc_deg, azi_deg"
              "${bn_sim_dir}/plan_columns.scn")
