# 64-bit ARM Linux (Debian arm64): aarch64-linux-gnu-g++ from crossbuild-essential-arm64, tests
# under qemu-aarch64 (qemu-user). Used by the `aarch64` preset.
set(CFIK_CROSS_TRIPLE aarch64-linux-gnu)
set(CFIK_CROSS_PROCESSOR aarch64)
set(CFIK_CROSS_QEMU qemu-aarch64)
# Debian 12's aarch64-linux-gnu-g++ 12.2 stops with an internal compiler error (in
# vect_transform_reduction, tree-vect-loop.cc:7457) on tests/firmware/vo/sphere_sphere_test.cpp at
# -O3; without the loop vectorizer it compiles. Remove when the cross compiler is newer.
set(CMAKE_CXX_FLAGS_INIT "-fno-tree-loop-vectorize")
include(${CMAKE_CURRENT_LIST_DIR}/CfikLinuxCross.cmake)
