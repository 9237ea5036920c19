# tests/firmware: the bare-metal Cortex-M4F integration example, a separate
# CMake project (the host build never configures it):
#   cmake -S tests/firmware -B build/fw && cmake --build build/fw
#   cmake --build build/fw --target run      # under QEMU mps2-an386
# It compiles the float core (src/*.c) with the firmware flags below plus
# -fstack-usage -fcallgraph-info=su (for tests/firmware/fw_report.py), and
# links fw.elf with its own startup, linker script and semihosting: no
# newlib syscalls, no heap, no printf (checked on the link map).
cmake_minimum_required(VERSION 3.25)
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
project(borenav_firmware C)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "")  # the optimisation level is FW_OPT below
set(FW_OPT -O2 CACHE STRING "optimisation of core and example")
set(FW_CPU -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard)
get_filename_component(BN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

file(GLOB BN_CORE ${BN_ROOT}/src/*.c)
add_library(borenav_m4f STATIC ${BN_CORE})
target_include_directories(borenav_m4f PUBLIC ${BN_ROOT}/include)
target_compile_definitions(borenav_m4f PUBLIC BORENAV_REAL_FLOAT=1)
target_compile_options(borenav_m4f PRIVATE ${FW_CPU} ${FW_OPT} -std=c99 -ffunction-sections
  -fdata-sections -fstack-usage -fcallgraph-info=su -Wall -Wextra -Wpedantic -Wshadow
  -Wstrict-prototypes -Wconversion -Wdouble-promotion -Werror)

add_executable(fw.elf main.c startup.c semihost.c fw_run.c fw_fmt.c)
target_include_directories(fw.elf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fw.elf PRIVATE ${FW_CPU} ${FW_OPT} -std=gnu99 -ffunction-sections
  -fdata-sections -fstack-usage -fcallgraph-info=su -Wall -Wextra -Wshadow -Werror)
target_link_options(fw.elf PRIVATE ${FW_CPU} -nostartfiles --specs=nano.specs
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -Wl,--gc-sections
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/fw.map -Wl,--cref)
target_link_libraries(fw.elf PRIVATE borenav_m4f m)
set_target_properties(fw.elf PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

# object files with every struct of the core, for their sizes (fw_report.py)
add_library(fw_sizes OBJECT fw_sizes.c)
target_include_directories(fw_sizes PRIVATE ${BN_ROOT}/include)
target_compile_definitions(fw_sizes PRIVATE BORENAV_REAL_FLOAT=1)
target_compile_options(fw_sizes PRIVATE ${FW_CPU} -O0 -std=c99 -fno-common)

find_program(QEMU_ARM qemu-system-arm)
add_custom_target(run
  COMMAND ${QEMU_ARM} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -icount shift=0 -kernel $<TARGET_FILE:fw.elf>
  DEPENDS fw.elf USES_TERMINAL)
