# tutorial_step.cmake: run the command blocks of one section of
# docs/tutorial.md exactly as they are written there, then (CHECK=ON) check
# the numbers the tutorial quotes for that section.
#
#   cmake -DDOC=docs/tutorial.md -DSTEP=NAME -DSRC=<source dir> -DWORK=<dir>
#         -DPATHS=<dir of borenav>:<dir of traj_error> [-DCHECK=ON -DFLOAT=ON|OFF]
#         [-DFIGURES=<dir>] -P tutorial_step.cmake
# FIGURES: copy the figures the blocks made there (the tutorial-figures target).
# BIN_LINK: make WORK/build/default/cli a link to this directory.
#
# A block belongs to STEP when the line before its ```sh fence is
# `<!-- test: STEP -->`.  The blocks run with `sh -e` in WORK, where `data`
# is a link to the source's data/ and `docs/figures/` is a directory of its
# own, so the commands read the bundled data and write their figures beside
# the test's files (the committed figures are made the same way in the
# source directory: the `tutorial-figures` target).  The expected values
# and their tolerances are in tests/cli/tutorial.cmake's comments and in
# the checks below.
cmake_minimum_required(VERSION 3.25)
foreach(v DOC STEP SRC WORK PATHS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "tutorial_step.cmake: -D${v}= is required")
  endif()
endforeach()

# --- the blocks ---------------------------------------------------------
# (awk, not file(STRINGS): a CMake list would split the commands at `;` and
# join lines that end in a backslash)
execute_process(COMMAND awk -v "m=<!-- test: ${STEP} -->" [=[
  $0 == m { s = 1; next }
  s == 1 && /^```sh/ { s = 2; n++; next }
  s == 1 { print "marker not followed by a ```sh block" > "/dev/stderr"; exit 3 }
  s == 2 && /^```/ { s = 0; next }
  s == 2 { print }
  END { if (n == 0) { print "no block marked " m > "/dev/stderr"; exit 4 } }
]=] ${DOC} OUTPUT_VARIABLE script ERROR_VARIABLE why RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${DOC}: step ${STEP}: ${why}")
endif()
string(REGEX MATCHALL "\n" nl "${script}")
list(LENGTH nl nlines)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/docs/figures)
file(CREATE_LINK ${SRC}/data ${WORK}/data SYMBOLIC)
if(DEFINED BIN_LINK)
  # blocks that call build/default/cli/borenav (README.md) find this build's
  file(MAKE_DIRECTORY ${WORK}/build/default)
  file(CREATE_LINK ${BIN_LINK} ${WORK}/build/default/cli SYMBOLIC)
endif()
file(WRITE ${WORK}/${STEP}.sh "${script}")
set(ENV{PATH} "${PATHS}:$ENV{PATH}")
set(ENV{BORENAV_PROGRESS} 0)
execute_process(COMMAND sh -e ${WORK}/${STEP}.sh WORKING_DIRECTORY ${WORK}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
file(WRITE ${WORK}/${STEP}.out "${out}")
file(WRITE ${WORK}/${STEP}.err "${err}")
message(STATUS "${nlines} command lines of ${STEP} ran, output in ${WORK}/${STEP}.out")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the ${STEP} commands of ${DOC} failed (${rc}):\n${err}")
endif()
if(DEFINED FIGURES)
  file(GLOB svgs ${WORK}/docs/figures/*.svg)
  file(COPY ${svgs} DESTINATION ${FIGURES})
  message(STATUS "copied to ${FIGURES}: ${svgs}")
endif()
if(NOT CHECK)
  return()
endif()

# --- checks -------------------------------------------------------------
set(failed 0)
# expect(LABEL VALUE LO HI): LO <= VALUE <= HI (CMake compares as numbers)
function(expect label value lo hi)
  if("${value}" STREQUAL "" OR value LESS lo OR value GREATER hi)
    message(STATUS "FAIL ${label}: ${value} not in [${lo}, ${hi}]")
    set(failed 1 PARENT_SCOPE)
  else()
    message(STATUS "ok   ${label}: ${value} in [${lo}, ${hi}]")
  endif()
endfunction()
# first match of REGEX in the output: its capture groups in OUT_1 ... OUT_n
function(grab regex)
  if(NOT out MATCHES "${regex}")
    message(STATUS "FAIL no line matching '${regex}' in ${STEP}.out")
    set(failed 1 PARENT_SCOPE)
    return()
  endif()
  foreach(i RANGE 1 ${CMAKE_MATCH_COUNT})
    set(OUT_${i} "${CMAKE_MATCH_${i}}" PARENT_SCOPE)
  endforeach()
endfunction()
# traj_error of CSV against TRUTH (both relative to WORK): max and end
# horizontal, max up, max azimuth in E_MAXH, E_ENDH, E_UP, E_AZI, end north
# and east in E_ENDN, E_ENDE
set(num "(-?[0-9.]+)")
function(traj csv truth)
  execute_process(COMMAND traj_error ${csv} ${truth} 1e9 1e9 WORKING_DIRECTORY ${WORK}
                  OUTPUT_VARIABLE o RESULT_VARIABLE r)
  if(NOT o MATCHES "horizontal ${num} m, \\|up\\| ${num} m, \\|azimuth\\| ${num} deg; end north ${num} m, east ${num} m, horizontal ${num} m")
    message(STATUS "FAIL traj_error ${csv} ${truth}: ${o}")
    set(failed 1 PARENT_SCOPE)
    return()
  endif()
  set(E_MAXH ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(E_UP ${CMAKE_MATCH_2} PARENT_SCOPE)
  set(E_AZI ${CMAKE_MATCH_3} PARENT_SCOPE)
  set(E_ENDN ${CMAKE_MATCH_4} PARENT_SCOPE)
  set(E_ENDE ${CMAKE_MATCH_5} PARENT_SCOPE)
  set(E_ENDH ${CMAKE_MATCH_6} PARENT_SCOPE)
endfunction()
# the cells of row ROW (1 = first data row, -1 = last) of a CSV as CSV_<column>
function(csv_row file row)
  file(STRINGS ${WORK}/${file} l)
  list(GET l 0 head)
  list(GET l ${row} r)
  string(REPLACE "," ";" head "${head}")
  string(REPLACE "," ";" r "${r}")
  foreach(c v IN ZIP_LISTS head r)
    set(CSV_${c} ${v} PARENT_SCOPE)
  endforeach()
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/tutorial_checks.cmake)

if(failed)
  message(FATAL_ERROR "the ${STEP} numbers are no longer those docs/tutorial.md quotes: update the tutorial (and the ranges in tutorial_checks.cmake) with the reason")
endif()
