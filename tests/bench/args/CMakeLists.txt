# The bench programs' command lines (cfik_worst_case, cfik_scenario_track, cfik_loop_jitter,
# cfik_ik_protocol): exit 2 with a message naming the argument for each kind of bad value, good
# values at the bounds still run (each invocation well under a second). Shell scripts beside
# this file; the programs run directly (no emulator): host builds only.
if(CMAKE_CROSSCOMPILING)
  return()
endif()

# bench/ is added after tests/ (the top-level CMakeLists.txt), so its programs are not targets
# yet here: the tests are declared at the end of the top-level directory, when they are.
function(_cfik_bench_args_tests)
  set(_dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  if(TARGET cfik_worst_case)
    add_test(NAME bench_worst_case_bad_arguments
             COMMAND sh ${_dir}/worst_case_arguments.sh $<TARGET_FILE:cfik_worst_case>)
    set_tests_properties(bench_worst_case_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
  endif()
  if(TARGET cfik_scenario_track)
    add_test(NAME bench_scenario_track_bad_arguments
             COMMAND sh ${_dir}/scenario_track_arguments.sh ${PROJECT_SOURCE_DIR}/tools/scenarios/paper_a_human.yaml
                     $<TARGET_FILE:cfik_scenario_track>)
    set_tests_properties(bench_scenario_track_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
  endif()
  if(TARGET cfik_loop_jitter)
    add_test(NAME bench_loop_jitter_bad_arguments
             COMMAND sh ${_dir}/loop_jitter_arguments.sh $<TARGET_FILE:cfik_loop_jitter>)
    set_tests_properties(bench_loop_jitter_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
  endif()
  if(TARGET cfik_ik_protocol)
    add_test(NAME bench_ik_protocol_bad_arguments
             COMMAND sh ${_dir}/ik_protocol_arguments.sh $<TARGET_FILE:cfik_ik_protocol>)
    set_tests_properties(bench_ik_protocol_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _cfik_bench_args_tests)
