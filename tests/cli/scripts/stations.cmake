# stations.cmake: simulate the well, replay it with stations, check them.
execute_process(COMMAND ${BN} simulate ${SCN} --rate 100 --form increments -o ${DIR}/well.log
                        --truth ${DIR}/truth.csv --truth-rate 1 --depth ${DIR}/depth.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${BN} replay ${DIR}/well.log --increments --rate 100 --lat 51.0794278
                        --lon -114.132858 --height 1106.6 --attitude 0,0,60 --output-rate 1
                        --zupt auto --depth ${DIR}/depth.csv --borehole 0.01 --stations auto
                        --survey-out ${DIR}/stations.csv --witsml ${DIR}/stations.xml
                        --bit-offset 10 --depth-still-m 0.0003 -o ${DIR}/traj.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
message(STATUS "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CHECK} ${DIR}/stations.csv ${DIR}/truth.csv 0.001 0.1 0.03 0.2 6
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stations differ from the truth beyond the tolerances above")
endif()
file(READ ${DIR}/stations.xml xml)
if(NOT xml MATCHES "<trajectorys xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">")
  message(FATAL_ERROR "the WITSML file has no trajectorys root")
endif()
string(REGEX MATCHALL "<trajectoryStation " stn "${xml}")
list(LENGTH stn nst)
if(nst LESS 7)
  message(FATAL_ERROR "the WITSML file has ${nst} stations")
endif()
