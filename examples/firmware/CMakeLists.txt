# SPDX-License-Identifier: MIT
# The pathctl firmware example for a Cortex-M4F (QEMU mps2-an386), a
# stand-alone project built with the toolchain file:
#   cmake -S examples/firmware -B build/firmware -DCMAKE_TOOLCHAIN_FILE=cmake/arm-cortex-m4f.cmake
#   cmake --build build/firmware
#   qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
#     -semihosting-config enable=on,target=native -icount shift=5 -kernel build/firmware/pathctl_fw.elf
# pathctl is vendored as a header directory (PATHCTL_INCLUDE_DIR); the
# firmware needs no Eigen (only the estimate/ headers use it).
cmake_minimum_required(VERSION 3.16)
project(pathctl_firmware CXX)

set(PATHCTL_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../include" CACHE PATH "pathctl's include directory")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXECUTABLE_SUFFIX ".elf")

set(linker_script "${CMAKE_CURRENT_SOURCE_DIR}/arm/mps2_an386.ld")
function(pathctl_firmware name)
  add_executable(${name} arm/startup.cpp)
  target_include_directories(${name} PRIVATE "${PATHCTL_INCLUDE_DIR}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror -fstack-usage)
  target_link_options(${name} PRIVATE -T "${linker_script}" -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  target_link_libraries(${name} PRIVATE m)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS "${linker_script}")
  # Float paths evaluate their curves in float: no double-precision
  # trigonometry emulated in software (see pathctl/path/shapes.hpp).
  target_compile_definitions(${name} PRIVATE PATHCTL_FLOAT_SHAPE_MATH ${ARGN})
endfunction()

# The closed loop, and the same program without the control code (the
# baseline of the size figures: start-up, semihosting and libc only).
pathctl_firmware(pathctl_fw)
pathctl_firmware(pathctl_fw_empty PATHCTL_FW_EMPTY)
