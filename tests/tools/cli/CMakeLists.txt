# cfik_run and cfik_sweep end to end (stdlib Python; the programs' paths come from ctest).
# The programs run directly (no emulator): host builds only.
if(NOT TARGET cfik_run OR NOT TARGET cfik_sweep OR CMAKE_CROSSCOMPILING)
  return()
endif()
add_test(NAME tools_test_cli COMMAND ${Python3_EXECUTABLE} -m unittest -v test_cli WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tools_test_cli PROPERTIES LABELS unit TIMEOUT 300
  ENVIRONMENT "CFIK_RUN=$<TARGET_FILE:cfik_run>;CFIK_SWEEP=$<TARGET_FILE:cfik_sweep>;PYTHONDONTWRITEBYTECODE=1")
