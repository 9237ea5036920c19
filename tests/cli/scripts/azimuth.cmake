# azimuth.cmake: simulate a well with LN-200 errors, replay it with the
# drilling aids from a coarse alignment, and hold the stations' azimuth and
# horizontal position (and their 1-sigma) against the truth with
# azimuth_check (tests/cli/azimuth_check.cpp).
#   -DBN=borenav -DCHECK=azimuth_check -DSCN=scenario -DDIR=dir -DSEED=n
#   -DRATE=log rate (Hz) -DFORM=rates|increments -DLAT -DLON -DH
#   -DBOUNDS="name=value;..."  (azimuth_check's bounds)
# Replay settings (docs/accuracy.md, "Azimuth"): --align-seconds 110 (the
# scenarios start with 120 s at rest), ZUPT/ZARU vetoed by the depth,
# along-hole speed, borehole constraint 0.01 m/s, ZUPT sigma 0.01 m/s, the
# noise model fixed (no vibration in these runs).
file(MAKE_DIRECTORY ${DIR})
set(form_opt "")
if(FORM STREQUAL "increments")
  set(form_opt --increments)
endif()
execute_process(COMMAND ${BN} simulate ${SCN} --imu ln200 --seed ${SEED} --time-column
                        -o ${DIR}/well.log --truth ${DIR}/truth.csv --truth-rate 10
                        --depth ${DIR}/depth.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${BN} replay ${DIR}/well.log --time-column ${form_opt} --rate ${RATE}
                        --lat ${LAT} --lon ${LON} --height ${H} --align-seconds 110
                        --zupt auto --zupt-sigma 0.01 --survey-noise --depth ${DIR}/depth.csv
                        --depth-still-m 0.0003 --borehole 0.01 --no-noise-adaptation
                        --stations auto --survey-out ${DIR}/stations.csv --output-rate 1
                        -o ${DIR}/traj.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
message(STATUS "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay failed (${rc}): ${err}")
endif()
file(REMOVE ${DIR}/well.log)
execute_process(COMMAND ${CHECK} ${DIR}/stations.csv ${DIR}/truth.csv ${BOUNDS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "azimuth_check: a figure is outside its bound (above)")
endif()
