# GoogleTest binaries and their ctest tests.
#
# cfik_add_gtest(NAME SOURCES <files> [LIBS <targets>] [LABELS <labels>] [TIMEOUT s] [ARGS ...]
#                [NO_PCH])
#   One binary and one ctest test of the same name. One ctest test per binary (or per
#   --gtest_filter, below): it works unchanged under CMAKE_CROSSCOMPILING_EMULATOR (qemu-user),
#   where discovering test cases at build time would run every binary twice under emulation.
# cfik_add_gtest_binary(NAME SOURCES <files> [LIBS <targets>] [NO_PCH])
#   The binary only; give it its ctest tests with cfik_add_gtest_cases.
# cfik_add_gtest_cases(NAME TARGET <binary> FILTER <gtest filter> [LABELS ...] [TIMEOUT s])
#   A ctest test that runs the suites of <binary> selected by FILTER. It fails when the filter
#   selects no test (gtest alone would report success), so a renamed suite cannot pass silently.
#   Used where several test files share one binary to compile the solver's templates once.
# cfik_add_gtest_cases_cover(NAME TARGET <binary> FILTERS <filter>...)
#   A ctest test that fails when <binary> holds a test that none of FILTERS selects (a new
#   suite that was not given to a cfik_add_gtest_cases would otherwise never run).
#
# Under an emulator (the ARM-Linux cross builds, qemu-user) every binary is compiled with
# CFIK_TEST_EMULATED: the slow randomised tests then use the case counts of the sanitizer build
# (the same code paths, fewer random cases; docs/cross.md, "Case counts under qemu-user").
#
# Every binary reuses one precompiled header, gtest.h and the Eigen modules the tests include
# (about 3 CPU-seconds of parsing per test file otherwise), unless NO_PCH: a binary whose own
# definitions change those headers (EIGEN_RUNTIME_NO_MALLOC) or whose flags make it unusable
# (-Wpedantic: CMake adds -Winvalid-pch, an error under -Werror) parses them itself.

# The settings every gtest binary and the precompiled header share.
function(_cfik_gtest_common target)
  cfik_default_warnings(${target})
  target_compile_definitions(${target} PRIVATE EIGEN_MPL2_ONLY)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    target_compile_definitions(${target} PRIVATE CFIK_TEST_EMULATED)
  endif()
endfunction()

function(_cfik_test_pch)
  if(TARGET cfik_test_pch)
    return()
  endif()
  file(CONFIGURE OUTPUT "${CMAKE_BINARY_DIR}/cfik_test_pch.cpp"
       CONTENT "// Carries the tests' precompiled header (tools/cmake/CfikTesting.cmake).\n")
  add_library(cfik_test_pch STATIC "${CMAKE_BINARY_DIR}/cfik_test_pch.cpp")
  target_link_libraries(cfik_test_pch PRIVATE GTest::gtest Eigen3::Eigen)
  _cfik_gtest_common(cfik_test_pch)
  target_precompile_headers(cfik_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                            <Eigen/Cholesky>)
endfunction()

function(cfik_add_gtest_binary name)
  cmake_parse_arguments(T "NO_PCH" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  _cfik_gtest_common(${name})
  if(NOT T_NO_PCH)
    _cfik_test_pch()
    target_precompile_headers(${name} REUSE_FROM cfik_test_pch)
  endif()
endfunction()

function(_cfik_gtest_properties name labels timeout)
  if(NOT labels)
    set(labels unit)
  endif()
  if(NOT timeout)
    set(timeout 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()

function(cfik_add_gtest name)
  cmake_parse_arguments(T "NO_PCH" "TIMEOUT" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  set(_pch)
  if(T_NO_PCH)
    set(_pch NO_PCH)
  endif()
  cfik_add_gtest_binary(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS} ${_pch})
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  _cfik_gtest_properties(${name} "${T_LABELS}" "${T_TIMEOUT}")
endfunction()

function(cfik_add_gtest_cases name)
  cmake_parse_arguments(T "" "TARGET;FILTER;TIMEOUT" "LABELS" ${ARGN})
  if(NOT T_TARGET OR NOT T_FILTER)
    message(FATAL_ERROR "cfik_add_gtest_cases(${name}): TARGET and FILTER are required")
  endif()
  add_test(NAME ${name} COMMAND ${T_TARGET} --gtest_filter=${T_FILTER})
  _cfik_gtest_properties(${name} "${T_LABELS}" "${T_TIMEOUT}")
  # gtest prints this and exits 0 when the filter matches nothing.
  set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "\\[  PASSED  \\] 0 tests")
endfunction()

function(cfik_add_gtest_cases_cover name)
  cmake_parse_arguments(T "" "TARGET" "FILTERS" ${ARGN})
  list(JOIN T_FILTERS ":" _all)
  add_test(NAME ${name} COMMAND ${T_TARGET} "--gtest_filter=-${_all}")
  # Everything excluded: gtest runs nothing and says so; anything else is an unlisted test.
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 0 tests\\.")
endfunction()
