# 64-bit ARM Linux (Debian arm64): aarch64-linux-gnu-g++ from crossbuild-essential-arm64, tests
# under qemu-aarch64 (qemu-user). Used by the `aarch64` preset.
set(CFIK_CROSS_TRIPLE aarch64-linux-gnu)
set(CFIK_CROSS_PROCESSOR aarch64)
set(CFIK_CROSS_QEMU qemu-aarch64)
# Debian 12's aarch64-linux-gnu-g++ 12.2 stops with an internal compiler error on one test file at
# -O3; tests/firmware/vo/CMakeLists.txt turns the loop vectorizer off for that file only, so the
# firmware and everything else is built as a user's aarch64 build would be.
include(${CMAKE_CURRENT_LIST_DIR}/CfikLinuxCross.cmake)
