# Unit tests of host-side libraries (cli/): they link bn_host.
target_link_libraries(test_smoother PRIVATE bn_host)
