# borenav: portable C99 strapdown inertial navigation for surveying wells
# while drilling with a FOG IMU.  The core (src/) is C99 + libm only; the
# CLI and tests (cli/, tests/) are host code in C++17 and use GeographicLib.
cmake_minimum_required(VERSION 3.25)
project(borenav VERSION 0.1.0 LANGUAGES C)

option(BORENAV_REAL_FLOAT "bn_real is float (default: double)" OFF)
option(BORENAV_WERROR     "treat warnings as errors" OFF)
option(BORENAV_SANITIZE   "build with AddressSanitizer + UBSan" OFF)
option(BORENAV_CORE_ONLY  "build only the core library (cross builds)" OFF)
option(BORENAV_FUZZ       "build the libFuzzer targets of tests/fuzz (clang), not the tests" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

include(GNUInstallDirs)

set(BN_C_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes)
if(BORENAV_REAL_FLOAT)
  list(APPEND BN_C_WARNINGS -Wconversion -Wdouble-promotion)
endif()
if(BORENAV_WERROR)
  list(APPEND BN_C_WARNINGS -Werror)
endif()
if(BORENAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BORENAV_FUZZ)
  # Everything instrumented for coverage-guided fuzzing, with ASan + UBSan
  # stopping at the first error; the targets link -fsanitize=fuzzer.
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BORENAV_FUZZ needs clang (libFuzzer): preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the core: one source per public header --------------------------------
file(GLOB BN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
add_library(borenav STATIC ${BN_CORE_SOURCES})
add_library(borenav::borenav ALIAS borenav)
set_target_properties(borenav PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(borenav PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(borenav PRIVATE ${BN_C_WARNINGS})
if(BORENAV_REAL_FLOAT)
  # PUBLIC: every user of the library must see the same bn_real.
  target_compile_definitions(borenav PUBLIC BORENAV_REAL_FLOAT=1)
  set(BN_PC_CFLAGS "-DBORENAV_REAL_FLOAT=1")
endif()
# libm by name, not by path, so the exported target is portable
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  target_link_libraries(borenav PUBLIC m)
  set(BN_PC_LIBS "-lm")
endif()

# ---- install: find_package(borenav) and pkg-config --------------------------
install(TARGETS borenav EXPORT borenavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/borenav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT borenavTargets NAMESPACE borenav::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borenav)
include(CMakePackageConfigHelpers)
# The two small templates live here (the top level is fixed: no cmake/ folder).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/borenavConfig.cmake.in [[
@PACKAGE_INIT@
include("${CMAKE_CURRENT_LIST_DIR}/borenavTargets.cmake")
check_required_components(borenav)
]])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/borenavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/borenavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borenav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/borenavConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/borenavConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/borenavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borenav)
# relocatable: the prefix is found from the .pc file's own directory
file(RELATIVE_PATH BN_PC_UP ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" BN_PC_UP "${BN_PC_UP}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/borenav.pc CONTENT [[
prefix=${pcfiledir}/@BN_PC_UP@
libdir=${prefix}/@CMAKE_INSTALL_LIBDIR@
includedir=${prefix}/@CMAKE_INSTALL_INCLUDEDIR@

Name: borenav
Description: portable C99 strapdown inertial navigation core for measurement-while-drilling surveys
Version: @PROJECT_VERSION@
Cflags: -I${includedir} @BN_PC_CFLAGS@
Libs: -L${libdir} -lborenav @BN_PC_LIBS@
]] @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/borenav.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(BORENAV_CORE_ONLY)
  return()
endif()

# ---- host side: CLI, tests, benchmarks -------------------------------------
enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
set(BN_CXX_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(BORENAV_WERROR)
  list(APPEND BN_CXX_WARNINGS -Werror)
endif()

add_subdirectory(cli)
if(BORENAV_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
enable_testing()
add_subdirectory(tests)
