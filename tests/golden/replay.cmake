# Golden and truth tests of `borenav replay` on the bundled sample log
# (label golden); tests/golden/replay/README.md says how the expected files
# were made and when they may be regenerated (`golden-regen`).
add_executable(csv_compare ${CMAKE_CURRENT_LIST_DIR}/csv_compare.cpp)
target_link_libraries(csv_compare PRIVATE bn_host)
target_compile_options(csv_compare PRIVATE ${BN_CXX_WARNINGS})

if(BORENAV_REAL_FLOAT)
  set(bn_real_name float)
else()
  set(bn_real_name double)
endif()
set(bn_gold_dir ${CMAKE_CURRENT_BINARY_DIR}/golden_replay)
file(MAKE_DIRECTORY ${bn_gold_dir})
set(bn_gold_log ${PROJECT_SOURCE_DIR}/data/sample_1hz.log)
set(bn_gold_truth ${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv)
set(bn_gold_want ${CMAKE_CURRENT_LIST_DIR}/replay/sample_1hz_${bn_real_name}.csv)
set(bn_gold_start --rate 1 --lat 51.0794278 --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30)
string(REPLACE ";" "|" bn_gold_start_bar "${bn_gold_start}")

# ---- golden: the replay against its committed expected output -------------
# Regression tolerances, per column.  The output is rounded to its printed
# decimals (replay.cpp), so identical arithmetic agrees exactly; what may
# differ on another machine is the last bit of libm's sin/cos/atan2.
# Measured sensitivity (tests/golden/replay/README.md): perturbing every
# 50th sample's fx by 1.2e-7 relative (one float rounding) moves the output
# by at most 0.3 mm (float) / 3 mm (double, whose free vertical channel
# and longer memory of small errors respond more), 7e-6 m/s, 2e-7 deg.
#  double: 2 units of the last printed decimal; a last-bit libm difference
#          (1e-16 relative) moves results by ~1e-9 of the above, far below.
#  float:  about 10x the one-rounding response above, so a different float
#          libm passes, while switching off any correction fails (the
#          smallest, coning, moves attitude by 2e-5 deg and position by 6 cm).
if(BORENAV_REAL_FLOAT)
  set(bn_gold_tols "t_s=0|lat_deg=2e-8|lon_deg=3e-8|h_m=2e-3|east_m=2e-3|north_m=2e-3|up_m=2e-3|ve_mps=2e-5|vn_mps=2e-5|vu_mps=2e-5|pitch_deg=2e-6|roll_deg=2e-6|azimuth_deg=2e-6")
else()
  set(bn_gold_tols "t_s=0|lat_deg=2e-10|lon_deg=2e-10|h_m=2e-4|east_m=2e-4|north_m=2e-4|up_m=2e-4|ve_mps=2e-6|vn_mps=2e-6|vu_mps=2e-6|pitch_deg=2e-7|roll_deg=2e-7|azimuth_deg=2e-7")
endif()
add_test(NAME golden.replay_sample_1hz
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                 "-DARGS=replay|${bn_gold_log}|${bn_gold_start_bar}" -DOUT=${bn_gold_dir}/sample_1hz.csv
                 -DWANT=${bn_gold_want} "-DTOLS=${bn_gold_tols}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
set_tests_properties(golden.replay_sample_1hz PROPERTIES LABELS golden FIXTURES_SETUP bn_gold_full)

# The same motion as a time-column increment log (generated here by the
# closed-form generator) must replay to the same trajectory: at 1 Hz the
# increments equal the rates and every interval is 1 s, so the same tolerances.
add_test(NAME golden.replay_forms_setup
         COMMAND gen_ln200 --rate 1 --time-column --increments -o ${bn_gold_dir}/sample_1hz_tinc.log)
set_tests_properties(golden.replay_forms_setup PROPERTIES LABELS golden FIXTURES_SETUP bn_gold_tinc)
add_test(NAME golden.replay_time_increment_form
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                 "-DARGS=replay|${bn_gold_dir}/sample_1hz_tinc.log|${bn_gold_start_bar}|--time-column|--increments"
                 -DOUT=${bn_gold_dir}/sample_1hz_tinc.csv -DWANT=${bn_gold_want} "-DTOLS=${bn_gold_tols}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
set_tests_properties(golden.replay_time_increment_form PROPERTIES LABELS golden
                     FIXTURES_REQUIRED bn_gold_tinc)

# `cmake --build B --target golden-regen` rewrites this build's expected file
# (double or float); commit a regeneration only with its reason.
add_custom_target(golden-regen
  COMMAND borenav_cli replay ${bn_gold_log} ${bn_gold_start} -o ${bn_gold_want}
  COMMENT "regenerating ${bn_gold_want}" VERBATIM)

# ---- truth: the replay against the closed-form truth ------------------------
# What the double mechanization cannot reproduce at 1 Hz (data/README.md): the
# turns start and stop within one sample, a step in rate that the two-sample
# coning and sculling corrections (which assume rates linear across two
# samples) misread.  At each of the 12 steps the sculling term
# (1/12) dv_{k-1} x dtheta_k is off by about g w dt^2 / 12 = 1.4e-2 m/s and
# the coning term (1/12) dtheta_{k-1} x dtheta_k by We w dt^2 / 12 = 1.1e-7
# rad = 6e-6 deg (w = 1 deg/s, dt = 1 s).  Start and stop errors have
# opposite signs, so velocity errors last about one turn (45..180 s).
# Measured (double): 1.2e-2 m/s, 0.83 m east, 0.28 m north, 1.2e-5 deg; free
# vertical 0.55 m.  Tolerances: velocity 3e-2 m/s (two steps' worth), position
# 1.5 m (the step error over 100 s of turn), attitude 3e-5 deg (five steps).
# The float build adds attitude rounding, a random walk of ~6e-8 rad per
# step: sqrt(1500) x 6e-8 = 2.3e-6 rad = 1.3e-4 deg (measured 1.6e-4), whose
# tilt moves the position by up to g tilt t^2 / 2 over the last 900 s (9 m;
# measured 1.5 m north).  Float tolerances: attitude 4e-4 deg, position 3 m.
# Degrees of latitude/longitude: 1 m = 9.0e-6 deg lat, 1.43e-5 deg lon here.
if(BORENAV_REAL_FLOAT)
  set(bn_truth_tols "t_s=0|lat_deg=2.7e-5|lon_deg=4.3e-5|east_m=3|north_m=3|ve_mps=3e-2|vn_mps=3e-2|pitch_deg=4e-4|roll_deg=4e-4|azimuth_deg=4e-4")
  set(bn_truth_v "h_m=3|up_m=3|vu_mps=5e-3")
else()
  set(bn_truth_tols "t_s=0|lat_deg=1.4e-5|lon_deg=2.2e-5|east_m=1.5|north_m=1.5|ve_mps=3e-2|vn_mps=3e-2|pitch_deg=3e-5|roll_deg=3e-5|azimuth_deg=3e-5")
  set(bn_truth_v "h_m=1.5|up_m=1.5|vu_mps=5e-3")
endif()
# height held: h exactly the start height (printed to 0.1 mm), vU = 0
add_test(NAME golden.replay_truth_hold_height
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                 "-DARGS=replay|${bn_gold_log}|${bn_gold_start_bar}|--hold-height"
                 -DOUT=${bn_gold_dir}/truth_hold.csv -DWANT=${bn_gold_truth}
                 "-DTOLS=${bn_truth_tols}|h_m=1e-4|up_m=1e-4|vu_mps=0"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
# free vertical channel: the unstable channel amplifies the same step errors
# (time constant sqrt(R / 2g) = 570 s); measured 0.55 m (double), 1.0 m (float)
add_test(NAME golden.replay_truth_free
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                 "-DARGS=replay|${bn_gold_log}|${bn_gold_start_bar}"
                 -DOUT=${bn_gold_dir}/truth_free.csv -DWANT=${bn_gold_truth}
                 "-DTOLS=${bn_truth_tols}|${bn_truth_v}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
set_tests_properties(golden.replay_truth_hold_height golden.replay_truth_free
                     PROPERTIES LABELS golden)

# The step errors above scale as dt^2: the same motion at 10 Hz (generated
# here) must be 100x closer.  Measured (double): 2.9 mm north, 8.2 mm east,
# 1.3e-4 m/s, 2e-7 deg (the last at the printed resolution).  Tolerances:
# 1/50 of the 1 Hz ones for position and velocity (order-2 convergence with
# margin), attitude 1e-6 deg (10 printed units).  Double only: in the float
# build the attitude rounding grows with the number of turning steps instead
# (measured at 2/5/10/100/400 Hz: azimuth error 2.3e-4/4.8e-4/2.4e-3/1.8e-2/
# 3.1e-4 deg; 0.18/1.8/16/108/5.5 m north), a property of the float core's
# attitude update reported in data/README.md, not of the discretization this
# test checks.
if(NOT BORENAV_REAL_FLOAT)
  add_test(NAME golden.replay_10hz_setup
           COMMAND gen_ln200 --rate 10 -o ${bn_gold_dir}/sample_10hz.log
                   --truth ${bn_gold_dir}/sample_10hz_truth.csv --truth-rate 1)
  set_tests_properties(golden.replay_10hz_setup PROPERTIES LABELS golden FIXTURES_SETUP bn_gold_10hz)
  set(bn_10hz_tols "t_s=0|lat_deg=2.8e-7|lon_deg=4.4e-7|east_m=0.03|north_m=0.03|ve_mps=6e-4|vn_mps=6e-4|pitch_deg=1e-6|roll_deg=1e-6|azimuth_deg=1e-6")
  add_test(NAME golden.replay_truth_10hz
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                   "-DARGS=replay|${bn_gold_dir}/sample_10hz.log|--rate|10|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|2,-1.5,30|--hold-height|--output-rate|1"
                   -DOUT=${bn_gold_dir}/truth_10hz.csv -DWANT=${bn_gold_dir}/sample_10hz_truth.csv
                   "-DTOLS=${bn_10hz_tols}|h_m=1e-4|up_m=1e-4|vu_mps=0"
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
  set_tests_properties(golden.replay_truth_10hz PROPERTIES LABELS golden FIXTURES_REQUIRED bn_gold_10hz)
endif()

# --output-rate decimates the rows, not the navigation: every 10th row of the
# full replay (the golden test's output), bit for bit, and the initial row.
add_test(NAME golden.replay_output_rate
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:borenav_cli> -DCMP=$<TARGET_FILE:csv_compare>
                 "-DARGS=replay|${bn_gold_log}|${bn_gold_start_bar}|--output-rate|0.1"
                 -DOUT=${bn_gold_dir}/decimated.csv -DWANT=${bn_gold_dir}/sample_1hz.csv -DEVERY=10
                 "-DTOLS=t_s=0|lat_deg=0|lon_deg=0|h_m=0|east_m=0|north_m=0|up_m=0|ve_mps=0|vn_mps=0|vu_mps=0|pitch_deg=0|roll_deg=0|azimuth_deg=0"
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replay_compare.cmake)
set_tests_properties(golden.replay_output_rate PROPERTIES LABELS golden FIXTURES_REQUIRED bn_gold_full)
