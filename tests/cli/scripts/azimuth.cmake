# azimuth.cmake: simulate a well with LN-200 errors, replay it with the
# drilling aids from a coarse alignment, and hold the stations' azimuth and
# horizontal position (and their 1-sigma) against the truth with
# azimuth_check (tests/cli/azimuth_check.cpp).
#   -DBN=borenav -DCHECK=azimuth_check -DSCN=scenario -DDIR=dir -DSEED=n
#   (without CHECK the listing and truth are only written: station_mc.cmake)
#   -DRATE=log rate (Hz) -DFORM=rates|increments -DLAT -DLON -DH
#   -DBOUNDS="name=value;..."  (azimuth_check's bounds)
#   -DIMU=spec: the simulated IMU (default ln200; the filter keeps ln200)
#   -DDEPTH_NOISE=m -DDEPTH_PPM=p: the simulated depth log's reading error and
#   scale error sigma (default exact), told to the filter as --depth-sigma and
#   --depth-scale-ppm; -DDEPTH_STILL=m the ZUPT veto's --depth-still-m
#   (default 0.0003: exact readings)
#   -DHOLE_LINE=m|off: --hole-line (default 0.01 m)
#   -DSTART_SIGMA=m: --start-sigma (default the replay's, 0.01 m)
# Replay settings (docs/accuracy.md, "Azimuth"): --align-seconds 110 (the
# scenarios start with 120 s at rest), ZUPT/ZARU vetoed by the depth,
# measured depth, borehole constraint 0.01 m/s and as position (--hole-line
# 0.01 m), ZUPT sigma 0.01 m/s, the
# noise model fixed (no vibration in these runs).
#   or -DLOG=log -DTRUTH=truth.csv -DDEPTH=depth.csv: replay these (kept)
#   instead of simulating SCN
file(MAKE_DIRECTORY ${DIR})
set(sim_depth "")
set(rep_depth "")
if(DEFINED DEPTH_NOISE)
  list(APPEND sim_depth --depth-noise ${DEPTH_NOISE})
  list(APPEND rep_depth --depth-sigma ${DEPTH_NOISE})
endif()
if(DEFINED DEPTH_PPM)
  list(APPEND sim_depth --depth-scale-ppm ${DEPTH_PPM})
  list(APPEND rep_depth --depth-scale-ppm ${DEPTH_PPM})
endif()
if(NOT DEFINED HOLE_LINE)
  set(HOLE_LINE 0.01)
endif()
set(hl_opt "")
if(NOT HOLE_LINE STREQUAL "off")
  set(hl_opt --hole-line ${HOLE_LINE})
endif()
if(DEFINED START_SIGMA)
  list(APPEND rep_depth --start-sigma ${START_SIGMA})
endif()
if(NOT DEFINED DEPTH_STILL)
  set(DEPTH_STILL 0.0003)
endif()
set(form_opt "")
if(FORM STREQUAL "increments")
  set(form_opt --increments)
endif()
if(DEFINED LOG)
  set(log ${LOG})
  set(truth ${TRUTH})
  set(depth ${DEPTH})
  set(time_opt "")
else()
  set(log ${DIR}/well.log)
  set(truth ${DIR}/truth.csv)
  set(depth ${DIR}/depth.csv)
  set(time_opt --time-column)
  if(NOT DEFINED IMU)
    set(IMU ln200)
  endif()
  execute_process(COMMAND ${BN} simulate ${SCN} --imu ${IMU} --seed ${SEED} --time-column
                          -o ${log} --truth ${truth} --truth-rate 10 --depth ${depth}
                          ${sim_depth}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate failed (${rc}): ${err}")
  endif()
endif()
execute_process(COMMAND ${BN} replay ${log} ${time_opt} ${form_opt} --rate ${RATE}
                        --lat ${LAT} --lon ${LON} --height ${H} --align-seconds 110
                        --zupt auto --zupt-sigma 0.01 --survey-noise --depth ${depth}
                        --depth-still-m ${DEPTH_STILL} ${rep_depth} --borehole 0.01 ${hl_opt} --no-noise-adaptation
                        --stations auto --survey-out ${DIR}/stations.csv --output-rate 1
                        -o ${DIR}/traj.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
message(STATUS "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay failed (${rc}): ${err}")
endif()
if(NOT DEFINED LOG)
  file(REMOVE ${log})
endif()
if(CHECK)
  execute_process(COMMAND ${CHECK} ${DIR}/stations.csv ${truth} ${BOUNDS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "azimuth_check: a figure is outside its bound (above)")
  endif()
endif()
