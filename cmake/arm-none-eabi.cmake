# CMake toolchain file for bare-metal Arm Cortex-M with the GNU Arm
# Embedded toolchain (Debian: gcc-arm-none-eabi).  Default CPU: Cortex-M0+.
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -S . -B build-m0plus
#   cmake ... -DFXR_ARM_CPU_FLAGS="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
# The compiler is checked by compiling a static library (no link: a bare
# metal link needs the project's startup code and linker script, which the
# project adds to its executables itself).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(FXR_ARM_TRIPLE "arm-none-eabi" CACHE STRING "prefix of the cross tools (TRIPLE-gcc, TRIPLE-ar)")
set(FXR_ARM_CPU_FLAGS "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft" CACHE STRING "CPU flags for every compile and link")

find_program(CMAKE_C_COMPILER ${FXR_ARM_TRIPLE}-gcc)
find_program(CMAKE_ASM_COMPILER ${FXR_ARM_TRIPLE}-gcc)
find_program(CMAKE_AR ${FXR_ARM_TRIPLE}-ar)
find_program(CMAKE_RANLIB ${FXR_ARM_TRIPLE}-ranlib)
if(NOT CMAKE_C_COMPILER)
  message(FATAL_ERROR "arm-none-eabi.cmake: ${FXR_ARM_TRIPLE}-gcc not found (Debian: apt-get install gcc-arm-none-eabi)")
endif()
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FXR_ARM_TRIPLE FXR_ARM_CPU_FLAGS)

set(CMAKE_C_FLAGS_INIT "${FXR_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${FXR_ARM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${FXR_ARM_CPU_FLAGS} -Wl,--gc-sections")

# Look for libraries and packages in the target's prefixes only, programs on the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)   # CMAKE_PREFIX_PATH finds an fxr install; fxrConfig.cmake refuses another processor's
