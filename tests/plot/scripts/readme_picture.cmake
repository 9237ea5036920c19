# readme_picture.cmake: the README's picture (docs/figures/iscwsa_wells.svg)
# is what its documented command makes from the bundled data now.  When the
# SVG style changes on purpose, make it again with the commands in
# docs/cli.md ("The README picture").
#   cmake -DCMD=borenav -DSRC=source_dir -DWORK=dir -P readme_picture.cmake
file(MAKE_DIRECTORY ${WORK})
foreach(w 1 2 3)
  execute_process(COMMAND ${CMD} survey --plan ${SRC}/data/iscwsa/iscwsa_${w}.csv
                          -o ${WORK}/iscwsa_${w}.csv RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "borenav survey of iscwsa_${w}.csv failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND ${CMD} plot ${WORK}/iscwsa_1.csv ${WORK}/iscwsa_2.csv ${WORK}/iscwsa_3.csv
                        --kind well --labels "ISCWSA #1,ISCWSA #2,ISCWSA #3"
                        --title "ISCWSA test wells (data/iscwsa), minimum curvature by borenav survey"
                        -o ${WORK}/iscwsa_wells.svg RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "borenav plot failed (${rc})")
endif()
file(READ ${WORK}/iscwsa_wells.svg made)
file(READ ${SRC}/docs/figures/iscwsa_wells.svg committed)
if(NOT made STREQUAL committed)
  message(FATAL_ERROR "docs/figures/iscwsa_wells.svg differs from what its command makes now "
                      "(${WORK}/iscwsa_wells.svg): make it again (docs/cli.md, \"The README picture\")")
endif()
message(STATUS "docs/figures/iscwsa_wells.svg is up to date")
