# candump -L logging (a CanTransport decorator) and cfik_can_replay, which reads such logs back
# (ours or candump's) as a decoded timeline and checks a CSP run's bring-up, SYNC cadence and
# target limits.
if(NOT TARGET cfik_bus_config)
  return()
endif()
add_library(cfik_can_log STATIC src/candump.cpp src/replay.cpp)
target_include_directories(cfik_can_log PUBLIC include)
target_link_libraries(cfik_can_log PUBLIC cfik_bus_config cfik_hal_canopen)
cfik_default_warnings(cfik_can_log)

add_executable(cfik_can_replay src/replay_main.cpp)
target_link_libraries(cfik_can_replay PRIVATE cfik_can_log cfik_args)
set_target_properties(cfik_can_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
cfik_default_warnings(cfik_can_replay)
