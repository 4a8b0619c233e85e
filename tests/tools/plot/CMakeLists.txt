# Python tests of tools/plot/plot_run.py and bench/worst_case/{callgrind,scenario}_report.py
# (stdlib unittest; synthetic report folders and dumps, no cfik binary needed).
#
# plot_run.py runs under the interpreter cfik_run draws the plots with (Debian's /usr/bin/python3,
# which python3-matplotlib serves, else Python3_EXECUTABLE). plot_run_png_py needs matplotlib in
# it and reports SKIPPED (exit status 77) when it is missing; plot_run_py does not need it.
# They test host scripts, nothing of the target: not in the cross builds.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
if(EXISTS /usr/bin/python3)
  set(_cfik_plot_python /usr/bin/python3)
else()
  set(_cfik_plot_python ${Python3_EXECUTABLE})
endif()

add_test(NAME plot_run_py
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONDONTWRITEBYTECODE=1"
          ${_cfik_plot_python} -m unittest -v test_plot_run
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME plot_run_png_py
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONDONTWRITEBYTECODE=1"
          ${_cfik_plot_python} test_plot_run_png.py -v
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(plot_run_py plot_run_png_py PROPERTIES LABELS unit TIMEOUT 120)
set_tests_properties(plot_run_png_py PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME bench_reports_py
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONDONTWRITEBYTECODE=1"
          ${Python3_EXECUTABLE} -m unittest -v test_bench_reports
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(bench_reports_py PROPERTIES LABELS unit TIMEOUT 120)
