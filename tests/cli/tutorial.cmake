# docs/tutorial.md stays true: each of its five sections is a test that
# runs the section's command blocks exactly as written (marked
# `<!-- test: NAME -->` in the page) in a scratch directory, with borenav
# and traj_error on the PATH, then checks every number the section's
# tables quote (scripts/tutorial_checks.cmake: the ranges and why).
# Labels cli and accuracy.  The figures of the page come from the same
# blocks: `cmake --build <dir> --target tutorial-figures` runs them in the
# source directory (data/ read, docs/figures/tutorial_*.svg written; the
# scratch files go to a temporary directory in the build tree).
set(bn_tut_doc ${PROJECT_SOURCE_DIR}/docs/tutorial.md)
set(bn_tut_paths "$<TARGET_FILE_DIR:borenav_cli>:$<TARGET_FILE_DIR:traj_error>")
if(BORENAV_REAL_FLOAT)
  set(bn_tut_float ON)
else()
  set(bn_tut_float OFF)
endif()
set(bn_tut_steps calibration flp lab vibration temperature)
set(bn_tut_regen "")
foreach(step IN LISTS bn_tut_steps)
  add_test(NAME cli.tutorial.${step}
           COMMAND ${CMAKE_COMMAND} -DDOC=${bn_tut_doc} -DSTEP=${step} -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tutorial/${step} "-DPATHS=${bn_tut_paths}"
                   -DCHECK=ON -DFLOAT=${bn_tut_float}
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/tutorial_step.cmake)
  set_tests_properties(cli.tutorial.${step} PROPERTIES LABELS "cli;accuracy" TIMEOUT 300)
  list(APPEND bn_tut_regen COMMAND ${CMAKE_COMMAND} -DDOC=${bn_tut_doc} -DSTEP=${step}
       -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tutorial_figures/${step}
       "-DPATHS=${bn_tut_paths}" -DFIGURES=${PROJECT_SOURCE_DIR}/docs/figures
       -P ${CMAKE_CURRENT_LIST_DIR}/scripts/tutorial_step.cmake)
endforeach()
add_custom_target(tutorial-figures ${bn_tut_regen}
                  DEPENDS borenav_cli traj_error
                  COMMENT "running docs/tutorial.md's commands: docs/figures/tutorial_*.svg" VERBATIM)

# README.md's five-minute walk, run as written (its block is marked
# `<!-- test: readme-walk -->`; build/default/cli links to this build's tool)
add_test(NAME cli.readme.walk
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/README.md -DSTEP=readme-walk
                 -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tutorial/readme-walk
                 "-DPATHS=${bn_tut_paths}" -DBIN_LINK=$<TARGET_FILE_DIR:borenav_cli>
                 -DCHECK=ON -DFLOAT=${bn_tut_float}
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/tutorial_step.cmake)
set_tests_properties(cli.readme.walk PROPERTIES LABELS cli TIMEOUT 300)
