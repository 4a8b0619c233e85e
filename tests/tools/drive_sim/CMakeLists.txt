# cfik_drive_sim: its command-line checks and fault specs (cfik_drive_sim_cli), the simulated
# drive's fault behaviour over the memory bus, and the process's exit status for bad arguments.
if(NOT TARGET cfik_drive_sim_cli)
  return()
endif()
cfik_add_gtest(drive_sim_test_cli SOURCES cli_test.cpp faults_test.cpp
               LIBS cfik_drive_sim_cli cfik::hal_memory_bus LABELS unit)
target_compile_definitions(drive_sim_test_cli PRIVATE CFIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET cfik_drive_sim)
  add_test(NAME drive_sim_bad_arguments
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_arguments.sh ${PROJECT_SOURCE_DIR}/tools/scenarios/can/baxter_right.yaml
                   ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:cfik_drive_sim>)
  set_tests_properties(drive_sim_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
endif()
