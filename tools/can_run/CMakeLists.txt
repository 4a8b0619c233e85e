# cfik_can_run: a scenario with one arm on the CANopen CSP master over SocketCAN against
# cfik_drive_sim (docs/can-bus.md). Needs SocketCAN and the cell; cfik_cell is defined in
# tools/cell, added after this folder: linked by name, no TARGET check.
if(NOT CFIK_BUILD_PROGRAMS OR NOT TARGET cfik_hal_socketcan OR NOT TARGET cfik_can_log)
  return()
endif()
add_executable(cfik_can_run main.cpp)
target_link_libraries(cfik_can_run PRIVATE cfik_cell cfik_can_log cfik_bus_config cfik_hal_socketcan cfik_args)
set_target_properties(cfik_can_run PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
cfik_default_warnings(cfik_can_run)
