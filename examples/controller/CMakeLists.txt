# The example controller through the CMake route: the generated C as a subdirectory,
# linked into a host program or, with the shipped toolchain file, into a Cortex-M image
# for the QEMU MPS2 boards (examples/cortex-m: start-up code, linker script, semihosting).
#
#   cmake -S examples/controller -B build/controller -DFORCESTAB_REAL=float
#   cmake -S examples/controller -B build/controller-m4f -DFORCESTAB_REAL=float \
#         -DCMAKE_TOOLCHAIN_FILE=generated/c/arm-none-eabi.cmake -DFORCESTAB_CPU=m4f
#   cmake --build build/controller-m4f   # then: qemu-system-arm -M mps2-an386 -nographic
#                                        #   -semihosting-config enable=on,target=native -kernel controller.elf
cmake_minimum_required(VERSION 3.13)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "build type (Release by default)" FORCE)
endif()
project(forcestab_controller C)

set(FORCESTAB_GENERATED "${CMAKE_CURRENT_SOURCE_DIR}/../../generated/c" CACHE PATH "the generated C folder")
add_subdirectory(${FORCESTAB_GENERATED} forcestab)

add_executable(controller controller.c)
set_target_properties(controller PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(controller PRIVATE forcestab)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    set(BOARD "${CMAKE_CURRENT_SOURCE_DIR}/../cortex-m")
    target_sources(controller PRIVATE ${BOARD}/startup.c)
    # semihosting (printf and exit through the debugger interface) and float printf
    target_link_libraries(controller PRIVATE "-T${BOARD}/mps2.ld" --specs=rdimon.specs "-u _printf_float")
    set_target_properties(controller PROPERTIES SUFFIX ".elf")
endif()
