# 32-bit ARM Linux, hard-float (Debian armhf: ARMv7-A, VFPv3-D16, Thumb-2):
# arm-linux-gnueabihf-g++ from crossbuild-essential-armhf, tests under qemu-arm (qemu-user).
# Its point: size_t, long and pointers are 32 bits, so width assumptions fail here first.
# Used by the `armhf` preset.
set(CFIK_CROSS_TRIPLE arm-linux-gnueabihf)
set(CFIK_CROSS_PROCESSOR armv7l)
set(CFIK_CROSS_QEMU qemu-arm)
# GCC's armhf notes "parameter passing for argument of type ... changed in GCC 7.1" (-Wpsabi;
# 168 in one build, at std::vector iterators and an initializer_list) only matter when linking
# with code built by GCC < 7.1; every object here, and Debian 12's armhf libraries, come from GCC 12.
set(CMAKE_CXX_FLAGS_INIT "-Wno-psabi")
include(${CMAKE_CURRENT_LIST_DIR}/CfikLinuxCross.cmake)
