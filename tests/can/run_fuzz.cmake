# Runs the libFuzzer binary for a bounded time and checks it did at least MIN_RUNS inputs.
# -D FUZZER=... -D CORPUS=... -D MIN_RUNS=...
file(MAKE_DIRECTORY "${CORPUS}")
execute_process(COMMAND "${FUZZER}" -runs=${MIN_RUNS} -max_total_time=120 -max_len=256 -print_final_stats=1 "${CORPUS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer failed (exit ${rc}): a crash or an invariant abort; see the output above")
endif()
string(REGEX MATCH "Done ([0-9]+) runs" m "${err}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 LESS ${MIN_RUNS})
  message(FATAL_ERROR "fuzzer ran only '${CMAKE_MATCH_1}' inputs in the time bound (need ${MIN_RUNS})")
endif()
message("fuzz: ${CMAKE_MATCH_1} inputs, no finding")
