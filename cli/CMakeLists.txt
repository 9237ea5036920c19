# The host tool.  Every cli/*.cpp except main.cpp goes into bn_host, a static
# library the tests link too (log and CSV I/O, GeographicLib wrappers, the
# subcommands); main.cpp only dispatches.
file(GLOB bn_host_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM bn_host_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(bn_host STATIC ${bn_host_srcs})
target_include_directories(bn_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(bn_host PUBLIC borenav::borenav ${GeographicLib_LIBRARIES})
target_compile_options(bn_host PRIVATE ${BN_CXX_WARNINGS})
target_compile_definitions(bn_host PUBLIC BORENAV_VERSION="${PROJECT_VERSION}")

add_executable(borenav_cli main.cpp)
set_target_properties(borenav_cli PROPERTIES OUTPUT_NAME borenav)
target_link_libraries(borenav_cli PRIVATE bn_host)
target_compile_options(borenav_cli PRIVATE ${BN_CXX_WARNINGS})
install(TARGETS borenav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the manual page (docs/borenav.1): man borenav after installing
install(FILES ${PROJECT_SOURCE_DIR}/docs/borenav.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# `cmake --workflow --preset demo` builds this target: the README's main job.
# It replays the bundled sample log (data/README.md) with the height held and
# one row per 10 s, and prints where the trajectory went.
set(bn_demo_out ${PROJECT_BINARY_DIR}/demo/sample_1hz_trajectory.csv)
add_custom_target(demo
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/demo
  COMMAND borenav_cli replay data/sample_1hz.log --rate 1 --lat 51.0794278
          --lon -114.132858 --height 1106.6 --attitude 2,-1.5,30 --hold-height
          --output-rate 0.1 -o ${bn_demo_out}
  COMMAND ${CMAKE_COMMAND} -E echo "demo: trajectory of data/sample_1hz.log (truth: data/sample_1hz_truth.csv) written to ${bn_demo_out}"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL VERBATIM
  COMMENT "borenav demo: replay of the bundled sample log")
