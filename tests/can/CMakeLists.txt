# CANopen bus tests: faults in-process over the memory bus (label unit), the libFuzzer run of
# the master's frame decoding (label fuzz), and the vcan runs (label vcan; they skip with a
# message when the kernel has no AF_CAN and really run inside tools/vcan-vm).
if(NOT TARGET cfik_drive_sim_core)
  return()
endif()
cfik_add_gtest(can_test_csp_faults SOURCES test_csp_faults.cpp
               LIBS cfik_drive_sim_core cfik::hal_memory_bus cfik_hal_test_alloc_counter)
target_include_directories(can_test_csp_faults PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# libFuzzer: the build's compiler is g++, so the fuzzer is built by clang++ directly from the
# pure hal sources (no OS code) plus the target. Found at configure time; when clang's
# libFuzzer is missing the test prints why and is reported as skipped (exit 77). The fuzzer is a
# host program (the host's clang, the host's libFuzzer): a cross build has no such test, the
# native release build runs it. CFIK_FUZZ=OFF (the debug preset, which does not run label fuzz)
# leaves it out too.
if(CFIK_FUZZ AND NOT CMAKE_CROSSCOMPILING)
  find_program(CFIK_CLANGXX NAMES clang++ clang++-14)
  set(_fuzz_ok FALSE)
  if(CFIK_CLANGXX)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp
         "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n")
    execute_process(COMMAND ${CFIK_CLANGXX} -fsanitize=fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp
                            -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                    RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_QUIET)
    if(_probe_rc EQUAL 0)
      set(_fuzz_ok TRUE)
    endif()
  endif()
  if(_fuzz_ok)
    get_target_property(_co_sources cfik_hal_canopen SOURCES)
    set(_co_dir ${PROJECT_SOURCE_DIR}/hal/canopen)
    set(_srcs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_csp_master.cpp)
    foreach(s IN LISTS _co_sources)
      list(APPEND _srcs ${_co_dir}/${s})
    endforeach()
    set(_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_csp_master_bin)
    # A custom command has no header scanning: the headers it includes are listed (before
    # 2026-12-18 a header change did not rebuild the fuzzer, and a clang-only error in one went
    # unseen until a clean build).
    file(GLOB_RECURSE _fuzz_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/hal/include/*.hpp
         ${_co_dir}/*.hpp)
    add_custom_command(OUTPUT ${_fuzzer}
      COMMAND ${CFIK_CLANGXX} -std=c++17 -O2 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
              -I${PROJECT_SOURCE_DIR}/hal/include -I${_co_dir}/include -I${_co_dir} ${_srcs} -o ${_fuzzer}
      DEPENDS ${_srcs} ${_fuzz_headers} COMMENT "clang++ libFuzzer: fuzz_csp_master" VERBATIM)
    add_custom_target(can_fuzz_csp_master_build ALL DEPENDS ${_fuzzer})
    add_test(NAME can_fuzz_csp_master
             COMMAND ${CMAKE_COMMAND} -DFUZZER=${_fuzzer} -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus
                     -DMIN_RUNS=1000000 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  else()
    add_test(NAME can_fuzz_csp_master
             COMMAND sh -c "echo 'SKIP: clang++ with libFuzzer not found (apt-get install clang libclang-rt-14-dev)'; exit 77")
    set_tests_properties(can_fuzz_csp_master PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  set_tests_properties(can_fuzz_csp_master PROPERTIES LABELS fuzz TIMEOUT 200)
endif()

if(TARGET cfik_drive_sim AND TARGET cfik_bus_config)
  cfik_add_gtest(can_test_vcan_bus SOURCES test_vcan_bus.cpp
                 LIBS cfik_bus_config cfik::hal_socketcan LABELS vcan TIMEOUT 600)
  target_compile_definitions(can_test_vcan_bus PRIVATE CFIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CFIK_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(can_test_vcan_bus cfik_drive_sim)
endif()
if(TEST can_test_vcan_bus)
  set_tests_properties(can_test_vcan_bus PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

# The candump -L logger and cfik_can_replay (label unit), on logs built in the test.
if(TARGET cfik_can_log AND TARGET cfik_can_replay)
  cfik_add_gtest(can_test_can_log SOURCES test_can_log.cpp LIBS cfik_can_log cfik::hal_memory_bus)
  add_test(NAME can_replay_unreadable_log
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_unreadable.sh ${CMAKE_CURRENT_BINARY_DIR}/garbage_only.log
                   ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:cfik_can_replay>)
  set_tests_properties(can_replay_unreadable_log PROPERTIES LABELS unit TIMEOUT 30)
endif()

set(_can_bus_file ${PROJECT_SOURCE_DIR}/tools/scenarios/can/baxter_right.yaml)
set(_scenario_a ${PROJECT_SOURCE_DIR}/tools/scenarios/paper_a_human.yaml)
# Scenario A through the cell on the CSP master over vcan0 (cfik_can_run), its report checked.
if(TARGET cfik_can_run AND TARGET cfik_can_replay AND TARGET cfik_drive_sim)
  add_dependencies(cfik_can_run cfik_drive_sim)
  add_test(NAME can_run_scenario_a_vcan
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/can_run_vcan.py $<TARGET_FILE:cfik_can_run>
                   $<TARGET_FILE:cfik_can_replay> ${_scenario_a} ${_can_bus_file} ${CMAKE_CURRENT_BINARY_DIR}/can_run_a)
  set_tests_properties(can_run_scenario_a_vcan PROPERTIES LABELS vcan TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# python-can decodes a run independently; candump records it and cfik_can_replay checks that
# log. The run is cfik_can_run through scenario A when the cell is built, else the bus test.
if(TEST can_test_vcan_bus AND TARGET cfik_can_replay)
  if(TARGET cfik_can_run)
    set(_interop_run $<TARGET_FILE:cfik_can_run> ${_scenario_a} --bus-config ${_can_bus_file} --interface vcan0
                     --out ${CMAKE_CURRENT_BINARY_DIR}/interop/run --duration 6 --rate 50 --no-plots)
  else()
    set(_interop_run $<TARGET_FILE:can_test_vcan_bus>)
  endif()
  add_test(NAME can_interop_python_can
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interop_vcan.py ${_can_bus_file}
                   ${CMAKE_CURRENT_BINARY_DIR}/interop $<TARGET_FILE:cfik_can_replay> -- ${_interop_run})
  set_tests_properties(can_interop_python_can PROPERTIES LABELS vcan TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
