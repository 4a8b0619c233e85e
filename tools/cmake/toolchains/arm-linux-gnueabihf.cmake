# 32-bit ARM Linux, hard-float (Debian armhf: ARMv7-A, VFPv3-D16, Thumb-2):
# arm-linux-gnueabihf-g++ from crossbuild-essential-armhf, tests under qemu-arm (qemu-user).
# Its point: size_t, long and pointers are 32 bits, so width assumptions fail here first.
# Used by the `armhf` preset.
set(CFIK_CROSS_TRIPLE arm-linux-gnueabihf)
set(CFIK_CROSS_PROCESSOR armv7l)
set(CFIK_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/CfikLinuxCross.cmake)
