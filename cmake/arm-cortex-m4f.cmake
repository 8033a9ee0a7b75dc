# SPDX-License-Identifier: MIT
# CMake toolchain file for Arm Cortex-M4F firmware (hard float, single
# precision FPU) with Debian's gcc-arm-none-eabi and newlib (nano):
#   cmake -S examples/firmware -B build/firmware \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/arm-cortex-m4f.cmake
# pathctl itself is header-only: the firmware adds pathctl's include/ and
# compiles the headers it uses with these flags.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No host-style executable can be linked before the start-up code exists.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(PATHCTL_CORTEX_M4F_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${PATHCTL_CORTEX_M4F_FLAGS} -ffunction-sections -fdata-sections")
# No exceptions, no RTTI, no thread-safe static guards (no RTOS here).
set(CMAKE_CXX_FLAGS_INIT
    "${PATHCTL_CORTEX_M4F_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
# Own start-up code, newlib-nano, unused sections dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${PATHCTL_CORTEX_M4F_FLAGS} -nostartfiles --specs=nano.specs -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
