# Determinism (label cli, issue 11): the same input and options give
# byte-identical output across two runs and between file and stdin input
# (tests/cli/scripts/determinism.cmake), for replay (mechanization; the
# filter with ZUPT and height aid; the smoother, which goes through a
# temporary file), survey, simulate with a seed (the LN-200 error model
# draws from it: another seed must give another log) and plot.
set(bn_det_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_determinism)
file(MAKE_DIRECTORY ${bn_det_dir})
set(bn_det_site "--rate|1|--lat|51.0794278|--lon|-114.132858|--height|1106.6|--attitude|2,-1.5,30")
set(bn_det_log ${PROJECT_SOURCE_DIR}/data/sample_1hz.log)
function(bn_det name)
  cmake_parse_arguments(D "" "IN" "ARGS;OTHER" ${ARGN})
  set(defs "-DCMD=$<TARGET_FILE:borenav_cli>" "-DDIR=${bn_det_dir}" "-DNAME=${name}")
  string(REPLACE ";" "|" a "${D_ARGS}")
  list(APPEND defs "-DARGS=${a}")
  if(D_IN)
    list(APPEND defs "-DIN=${D_IN}")
  endif()
  if(D_OTHER)
    string(REPLACE ";" "|" o "${D_OTHER}")
    list(APPEND defs "-DOTHER_ARGS=${o}")
  endif()
  add_test(NAME cli.determinism.${name}
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_LIST_DIR}/scripts/determinism.cmake)
  set_tests_properties(cli.determinism.${name} PROPERTIES LABELS cli TIMEOUT 300)
endfunction()

bn_det(replay_mech IN ${bn_det_log} ARGS replay @IN@ ${bn_det_site} --hold-height)
bn_det(replay_filter IN ${bn_det_log}
       ARGS replay @IN@ ${bn_det_site} --zupt auto --height-aid 1106.6)
bn_det(replay_smooth IN ${bn_det_log}
       ARGS replay @IN@ ${bn_det_site} --zupt auto --height-aid 1106.6 --smooth)
bn_det(survey IN ${PROJECT_SOURCE_DIR}/data/iscwsa/iscwsa_1.csv ARGS survey --plan @IN@)
# 30 s at rest (12 000 sensor samples through the LN-200 model), 10 Hz log
file(WRITE ${bn_det_dir}/rest30.scn "lat_deg = 51.0794278\nlon_deg = -114.132858\nh_m = 1106.6\n"
     "rate_hz = 400\nlog_rate_hz = 10\nattitude_deg = 0.3, -0.2, 97.675\nhold = 30\n")
bn_det(simulate_seed ARGS simulate ${bn_det_dir}/rest30.scn --imu ln200 --seed 7 -o -
       OTHER simulate ${bn_det_dir}/rest30.scn --imu ln200 --seed 8 -o -)
bn_det(plot IN ${PROJECT_SOURCE_DIR}/data/sample_1hz_truth.csv
       ARGS plot @IN@ --kind well --labels truth -o -)
