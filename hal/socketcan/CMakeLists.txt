# Linux only (hal/CMakeLists.txt checks); needs <linux/can.h> but no CAN support in the kernel
# to build: without it open() fails cleanly with OpenStatus::no_can_support.
add_library(cfik_hal_socketcan STATIC socketcan_transport.cpp)
add_library(cfik::hal_socketcan ALIAS cfik_hal_socketcan)
target_include_directories(cfik_hal_socketcan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfik_hal_socketcan PUBLIC cfik_hal)
cfik_strict_warnings(cfik_hal_socketcan)
