# Shared body of the ARM-Linux toolchain files: the including file sets CFIK_CROSS_TRIPLE
# (the Debian cross-compiler prefix), CFIK_CROSS_PROCESSOR and CFIK_CROSS_QEMU before including
# this file.
#
# Compilers: Debian's crossbuild-essential-<arch> (<triple>-gcc / <triple>-g++).
# Libraries: the compilers' own sysroot /usr/<triple> plus Debian multiarch (/usr/lib/<triple>,
#   from `apt-get install libfoo-dev:<arch>`); header-only packages such as Eigen are found on
#   the host path (/usr/share/eigen3/cmake). The x86-64 libraries in /usr/lib/x86_64-linux-gnu are
#   never searched because CMAKE_LIBRARY_ARCHITECTURE names the target's multiarch directory.
# Programs (python3 for model_gen, nm, ...) are always the host's.
# Tests: ctest runs every test binary through qemu-user with the target's loader and libraries.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${CFIK_CROSS_PROCESSOR})

set(CMAKE_C_COMPILER ${CFIK_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${CFIK_CROSS_TRIPLE}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${CFIK_CROSS_TRIPLE})

set(CMAKE_FIND_ROOT_PATH /usr/${CFIK_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

find_program(CFIK_CROSS_QEMU_PROGRAM ${CFIK_CROSS_QEMU})
if(CFIK_CROSS_QEMU_PROGRAM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${CFIK_CROSS_QEMU_PROGRAM} -L /usr/${CFIK_CROSS_TRIPLE})
else()
  message(WARNING "${CFIK_CROSS_QEMU} not found (apt-get install qemu-user): tests will build but "
                  "ctest cannot run them")
endif()

# Packages whose -dev files Debian cannot install for a second architecture: small config files
# that pair the target's runtime library with the host's headers (see packages/).
if(NOT DEFINED yaml-cpp_DIR)
  set(yaml-cpp_DIR "${CMAKE_CURRENT_LIST_DIR}/packages" CACHE PATH "yaml-cpp for the cross build")
endif()
