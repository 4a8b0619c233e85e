# POSIX backends of the OS-free interfaces (the monotonic clock). Header-only.
add_library(cfik_hal_posix INTERFACE)
add_library(cfik::hal_posix ALIAS cfik_hal_posix)
target_include_directories(cfik_hal_posix INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfik_hal_posix INTERFACE cfik_hal)
