# The front end's host-side tests (calibration fit, FLP step size, CLI):
# links to bn_host and the simulated session header in this directory.
target_link_libraries(test_calib_fit PRIVATE bn_host)
target_include_directories(test_calib_fit PRIVATE ${CMAKE_CURRENT_LIST_DIR})
