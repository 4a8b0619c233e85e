# Worst-case timing evidence (docs/timing.md) over one corpus (corpus.hpp):
#   cfik_worst_case        every corpus call once; CSV of iterations / status / contract;
#                          --callgrind: one callgrind dump per solver call (callgrind_report.py)
#   cfik_bench_worst_case  Google Benchmark host timing per arm x entry point x case family
#   cfik_scenario_track    the paper scenarios' track calls, each run again on its own (--callgrind:
#                          one dump per call, scenario_report.py)
# The corpus reuses bench/ik_protocol (random reachable targets, rng, arm traits) and
# bench/track (the walking person). tests/firmware/solver/worst_case_test.cpp asserts the
# budget contract over the same corpus.
set(_cfik_wc_includes
    "${CMAKE_CURRENT_SOURCE_DIR}"
    "${CMAKE_CURRENT_SOURCE_DIR}/../ik_protocol"
    "${CMAKE_CURRENT_SOURCE_DIR}/../track")

add_executable(cfik_worst_case worst_case_main.cpp)
target_link_libraries(cfik_worst_case PRIVATE cfik_firmware cfik_args)
target_include_directories(cfik_worst_case PRIVATE ${_cfik_wc_includes})
cfik_default_warnings(cfik_worst_case)
set_target_properties(cfik_worst_case PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

add_executable(cfik_bench_worst_case worst_case_bench.cpp)
target_link_libraries(cfik_bench_worst_case PRIVATE cfik_firmware benchmark::benchmark)
target_include_directories(cfik_bench_worst_case PRIVATE ${_cfik_wc_includes})
cfik_default_warnings(cfik_bench_worst_case)
set_target_properties(cfik_bench_worst_case PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# The corpus's contract at the smallest track budget (track_iterations = 1, so at most 2
# iterations per call), on a shortened corpus; the default budget is tests/firmware/solver's
# worst_case_test. Exit status 1 on any broken contract; no timing assertions.
if(CFIK_BUILD_TESTS)
  add_test(NAME cfik_worst_case_track_budget_1
           COMMAND cfik_worst_case --track-steps 20 --solves 5 --track-iterations 1)
  set_tests_properties(cfik_worst_case_track_budget_1 PROPERTIES LABELS "bench-smoke" TIMEOUT 120)
endif()

# The paper's scenarios as the normal steps of track: every CFIK arm's track call of every cycle,
# run again on its own (scenario_report.py counts them under callgrind). Needs the cell (tools).
if(TARGET cfik_cell)
  add_executable(cfik_scenario_track scenario_track_main.cpp)
  target_link_libraries(cfik_scenario_track PRIVATE cfik_cell cfik_args)
  cfik_default_warnings(cfik_scenario_track)
  set_target_properties(cfik_scenario_track PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endif()
