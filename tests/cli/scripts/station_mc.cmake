# station_mc.cmake: the survey stations' Monte Carlo consistency
# (docs/accuracy.md, "The stations over 30 seeds"): SCN simulated with seeds
# 1..RUNS and replayed by azimuth.cmake (the same settings), then
# station_mc (tests/cli/station_mc.cpp) over the listings and truths with
# BOUNDS. The listings are kept, the truths, depth logs and trajectories removed.
#   -DBN=borenav -DMC=station_mc -DSCN=scenario
#   -DDIR=dir -DRUNS=n -DRATE -DFORM -DLAT -DLON -DH -DBOUNDS="name=value;..."
#   -DDEPTH_NOISE, -DDEPTH_PPM, -DDEPTH_STILL, -DHOLE_LINE, -DSTART_SIGMA: passed to azimuth.cmake
set(pairs "")
set(depth_opts "")
foreach(v DEPTH_NOISE DEPTH_PPM DEPTH_STILL HOLE_LINE START_SIGMA)
  if(DEFINED ${v})
    list(APPEND depth_opts -D${v}=${${v}})
  endif()
endforeach()
foreach(seed RANGE 1 ${RUNS})
  execute_process(COMMAND ${CMAKE_COMMAND} -DBN=${BN} -DSCN=${SCN}
                          -DDIR=${DIR}/${seed} -DSEED=${seed} -DRATE=${RATE} -DFORM=${FORM}
                          -DLAT=${LAT} -DLON=${LON} -DH=${H} -DBOUNDS= ${depth_opts}
                          -P ${CMAKE_CURRENT_LIST_DIR}/azimuth.cmake
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "seed ${seed}: ${out}")
  endif()
  list(APPEND pairs ${DIR}/${seed}/stations.csv ${DIR}/${seed}/truth.csv)
endforeach()
execute_process(COMMAND ${MC} ${pairs} ${BOUNDS} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
foreach(seed RANGE 1 ${RUNS})  # the listings are kept; the truths are 15 MB each, the trajectories 2
  file(REMOVE ${DIR}/${seed}/truth.csv ${DIR}/${seed}/depth.csv ${DIR}/${seed}/traj.csv)
endforeach()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "station_mc: a figure is outside its bound (above)")
endif()
