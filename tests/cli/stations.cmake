# Survey stations from an aided replay of the simulated well (label cli):
# the error-free well of data/sim/well.scn simulated at 100 Hz (increments)
# with its depth log, replayed with ZUPT (vetoed while the depth moves, with
# --depth-still-m 0.3 mm for this 0.1 mm-quantised depth log), the
# along-hole distance and the borehole constraint, stations taken at each
# connection.  Measured (22 Dec 2026): inclination within 1e-4 deg,
# azimuth within 0.046 deg (the ZARU's gyrocompass information is weak:
# ARW/(We cos lat sqrt(T)) = 2.3 deg per 2-min station, and the start's
# azimuth sigma is 0.57 deg), the INS position within 1.2 cm horizontally
# and 1 mm vertically (1.3 cm and 2 mm with the depth as window speeds), the minimum-curvature position within 0.14 m of the true
# path (minimum curvature over stations 28.5 m apart is not the simulated
# arc).  Tolerances: 1e-3 deg, 0.1 deg, 3 cm, 0.2 m.
add_executable(station_check ${CMAKE_CURRENT_LIST_DIR}/station_check.cpp)
target_link_libraries(station_check PRIVATE bn_host)
set(bn_st_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_stations)
file(MAKE_DIRECTORY ${bn_st_dir})
add_test(NAME cli.replay.stations_well
         COMMAND ${CMAKE_COMMAND} -DBN=$<TARGET_FILE:borenav_cli> -DCHECK=$<TARGET_FILE:station_check>
                 -DSCN=${PROJECT_SOURCE_DIR}/data/sim/well.scn -DDIR=${bn_st_dir}
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/stations.cmake)
set_tests_properties(cli.replay.stations_well PROPERTIES LABELS cli TIMEOUT 300)
bn_replay_expect(stations_need_depth 2 "--stations needs --depth FILE"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--stations|auto|--survey-out|${bn_st_dir}/x.csv")
bn_replay_expect(witsml_needs_stations 2 "--survey-out and --witsml need --stations"
                 "${bn_sample_log}|${bn_start}|--zupt|auto|--witsml|${bn_st_dir}/x.xml")
