# Tests of the CFIK solver (firmware/include/cfik/solver/).
#   cfik_solver_solve_test     solve: random targets (independent FK), wrap rule, point tasks
#   cfik_solver_track_test     track: limits, velocity limits, convergence, holding / evading
#   cfik_solver_warm_start_test track told its previous call: unchanged when the warm start does
#                              not apply, the previous motion as first iterate, safe when it does
#   cfik_solver_invalid_test   every invalid input: its status and safe outputs
#   cfik_solver_gradient_test  grad psi(q) vs finite differences of the summed psi(q)
#   cfik_solver_property_test  random scenes: limits, velocity limits, brute-force geometry
#   cfik_solver_section52_test the paper's Section 5.2 example (Baxter right arm)
#   cfik_solver_worst_case_test the budget contract over bench/worst_case's corpus (both arms)
#   cfik_solver_cholesky_test  the fixed-size Cholesky against Eigen::LLT and A = L L^T
#   cfik_solver_dls_test       damped least squares: residuals of the normal equations
#   cfik_solver_params_test    SolverParams::cast carries every field to the other scalar type
#
# The last three are small binaries of their own (no Solver in them). The first eight are one
# binary, cfik_solver_tests, compiled as one translation unit (UNITY_BUILD): every file
# instantiates the same Solver<arm, spheres, float/double> and its Eigen expressions, which is
# nearly all of a file's compile time, so one unit compiles them once instead of eight times.
# Each file stays its own ctest test (the names above), selected by its gtest suites.
set(_solver_test_files solve track warm_start invalid gradient property section52 worst_case)
set(_solver_test_sources)
foreach(_f IN LISTS _solver_test_files)
  list(APPEND _solver_test_sources "${CMAKE_CURRENT_SOURCE_DIR}/${_f}_test.cpp")
endforeach()
cfik_add_gtest_binary(cfik_solver_tests SOURCES ${_solver_test_sources} LIBS cfik_firmware)
set_target_properties(cfik_solver_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# The worst-case corpus lives with its benchmarks (header-only; it reuses bench/ik_protocol and
# bench/track).
target_include_directories(cfik_solver_tests PRIVATE "${PROJECT_SOURCE_DIR}/bench/worst_case"
                           "${PROJECT_SOURCE_DIR}/bench/ik_protocol" "${PROJECT_SOURCE_DIR}/bench/track")

# <file>: its gtest suites (typed suites as Suite/*).
set(_suites_solve "Solve/*:Table1Wrap.*")
set(_suites_track "Track/*:TrackHold.*:TrackStatic.*")
set(_suites_warm_start "WarmStart/*")
set(_suites_invalid "Invalid/*")
set(_suites_gradient "Gradient/*:GradientFloat.*")
set(_suites_property "Property/*")
set(_suites_section52 "Section52/*")
set(_suites_worst_case "WorstCase/*")
foreach(_f IN LISTS _solver_test_files)
  cfik_add_gtest_cases(cfik_solver_${_f}_test TARGET cfik_solver_tests FILTER "${_suites_${_f}}"
                       LABELS unit)
endforeach()
set(_all_suites)
foreach(_f IN LISTS _solver_test_files)
  list(APPEND _all_suites "${_suites_${_f}}")
endforeach()
cfik_add_gtest_cases_cover(cfik_solver_tests_all_selected TARGET cfik_solver_tests FILTERS ${_all_suites})

cfik_add_gtest(cfik_solver_cholesky_test SOURCES cholesky_test.cpp LIBS cfik_firmware LABELS unit)
cfik_add_gtest(cfik_solver_dls_test SOURCES dls_test.cpp LIBS cfik_firmware LABELS unit)
cfik_add_gtest(cfik_solver_params_test SOURCES params_test.cpp LIBS cfik_firmware LABELS unit)
