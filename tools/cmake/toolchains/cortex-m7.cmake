# Bare-metal Arm Cortex-M7 with the double-precision FPU (FPv5-D16), hard-float ABI, Thumb-2:
# arm-none-eabi-g++ from gcc-arm-none-eabi, C library newlib-nano (libnewlib-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib for the C++ headers). Used by the `cortex-m7` preset.
#
# Every translation unit is built the way real-time firmware must be: no exceptions, no RTTI, no
# thread-safe statics (they would pull in __cxa_guard_* and its lock), one section per function
# and object so the linker drops everything unreferenced. Programs link with their own startup
# and linker script (see tools/cmake/CfikBaremetal.cmake), never with crt0 or the newlib syscalls.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m7)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# No OS to link a test executable against while CMake probes the compiler.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CFIK_M7_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
set(CMAKE_C_FLAGS_INIT "${CFIK_M7_CPU_FLAGS} -ffunction-sections -fdata-sections")
# EIGEN_ALLOCA: Eigen code that needs a small workspace (e.g. a triangular solve with a matrix
# right-hand side) takes it from alloca when EIGEN_ALLOCA is defined and from malloc otherwise.
# Eigen defines it itself only on Linux/macOS or when <alloca.h> was included, which newlib's
# <stdlib.h> skips in strict ISO mode (-std=c++17). The firmware no longer uses such code (its
# Cholesky is its own, docs/cross.md); this keeps the bare-metal image on the host's path if any
# comes back, and the symbol check still fails the build on a heap reference.
# CFIK_HAL_NO_HEAP: the HAL interfaces' operator delete traps instead of calling the global one,
# so their virtual destructors do not link the heap (hal/include/cfik_hal/interface_delete.hpp).
set(CMAKE_CXX_FLAGS_INIT
    "${CFIK_M7_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-asynchronous-unwind-tables -DEIGEN_ALLOCA=__builtin_alloca -DCFIK_HAL_NO_HEAP=1")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${CFIK_M7_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Target libraries only from the toolchain; header-only Eigen from the host path.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3Config.cmake (header-only, host path)")
endif()

