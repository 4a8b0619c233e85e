# cfik_loop_jitter: wake-up lateness and cycle work of a 1 kHz ControlLoop on this host
# (docs/timing.md). Needs the loopback bus and the POSIX clock (Linux HAL builds only).
if(NOT TARGET cfik_hal_loopback OR NOT TARGET cfik_hal_posix)
  return()
endif()
add_executable(cfik_loop_jitter loop_jitter_main.cpp)
target_link_libraries(cfik_loop_jitter PRIVATE cfik_firmware cfik_hal_loopback cfik_hal_posix cfik_args)
cfik_default_warnings(cfik_loop_jitter)
set_target_properties(cfik_loop_jitter PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
