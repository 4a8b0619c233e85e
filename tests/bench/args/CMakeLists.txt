# The bench programs' command lines (cfik_worst_case, cfik_scenario_track, cfik_loop_jitter,
# cfik_ik_protocol): exit 2 with a message naming the argument for each kind of bad value, good
# values at the bounds still run (each invocation well under a second). Shell scripts beside
# this file; the programs run directly (no emulator): host builds only.
if(CMAKE_CROSSCOMPILING)
  return()
endif()

# bench/ is added after tests/ (the top-level CMakeLists.txt), so its programs are not targets
# yet here: the tests are declared at the end of the top-level directory, when they are.
# bench_<stem>_bad_arguments: <stem>_arguments.sh [ARGN...] <program>, when the program is built.
function(_cfik_bench_args_test program stem)
  if(TARGET ${program})
    add_test(NAME bench_${stem}_bad_arguments
             COMMAND sh ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${stem}_arguments.sh ${ARGN} $<TARGET_FILE:${program}>)
    set_tests_properties(bench_${stem}_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
  endif()
endfunction()
function(_cfik_bench_args_tests)
  _cfik_bench_args_test(cfik_worst_case worst_case)
  _cfik_bench_args_test(cfik_scenario_track scenario_track ${PROJECT_SOURCE_DIR}/tools/scenarios/paper_a_human.yaml)
  _cfik_bench_args_test(cfik_loop_jitter loop_jitter)
  _cfik_bench_args_test(cfik_ik_protocol ik_protocol)
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _cfik_bench_args_tests)
