# firmware/baremetal/compare_output.py, the comparison tools/cross-test trusts for the ARM runs of
# the step program (stdlib unittest on small synthetic outputs; no cfik binary needed). It tests
# a host script, nothing of the target: not in the cross builds.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
add_test(NAME baremetal_compare_output_py
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONDONTWRITEBYTECODE=1"
          ${Python3_EXECUTABLE} -m unittest -v test_compare_output
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(baremetal_compare_output_py PROPERTIES LABELS unit TIMEOUT 60)
