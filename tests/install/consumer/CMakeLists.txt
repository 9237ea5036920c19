# A minimal user of an installed borenav: .ci/run configures this project
# against `cmake --install` output (CMAKE_PREFIX_PATH=<prefix>) to prove that
# find_package(borenav) and the exported target borenav::borenav work.
# Not part of the borenav build (tests/CMakeLists.txt does not include it).
cmake_minimum_required(VERSION 3.25)
project(borenav_consumer LANGUAGES C)

find_package(borenav 0.1 REQUIRED CONFIG)

add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF)
# the public headers must be clean under a strict user's flags
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                       -Wstrict-prototypes -Werror)
target_link_libraries(consumer PRIVATE borenav::borenav)
