# Simulator tests (borenav simulate): the unit and accuracy tests that link
# the host library, and CLI tests of the subcommand.
target_link_libraries(test_sim_coning PRIVATE bn_host)
target_link_libraries(test_sim_nav PRIVATE bn_host)
