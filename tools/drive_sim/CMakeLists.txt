# The simulated CiA 402 drive node: a library (used in-process by tests/can over the memory
# bus), its command-line parsing (cfik_drive_sim_cli, unit-tested in tests/tools/drive_sim) and
# the cfik_drive_sim process (SocketCAN).
add_library(cfik_drive_sim_core STATIC src/drive_sim.cpp)
target_include_directories(cfik_drive_sim_core PUBLIC include)
target_link_libraries(cfik_drive_sim_core PUBLIC cfik_hal_canopen cfik_args)
cfik_default_warnings(cfik_drive_sim_core)

if(TARGET cfik_bus_config)
  add_library(cfik_drive_sim_cli STATIC src/cli.cpp)
  target_link_libraries(cfik_drive_sim_cli PUBLIC cfik_drive_sim_core cfik_bus_config cfik_hal_canopen)
  cfik_default_warnings(cfik_drive_sim_cli)
endif()

if(CFIK_BUILD_PROGRAMS AND TARGET cfik_hal_socketcan AND TARGET cfik_drive_sim_cli)
  add_executable(cfik_drive_sim src/main.cpp)
  target_link_libraries(cfik_drive_sim PRIVATE cfik_drive_sim_cli cfik_hal_socketcan)
  set_target_properties(cfik_drive_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
  cfik_default_warnings(cfik_drive_sim)
endif()
