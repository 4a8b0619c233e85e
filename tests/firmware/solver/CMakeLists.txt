# Tests of the CFIK solver (firmware/include/cfik/solver/).
#   cfik_solver_solve_test     solve: random targets (independent FK), wrap rule, point tasks
#   cfik_solver_track_test     track: limits, velocity limits, convergence, holding / evading
#   cfik_solver_invalid_test   every invalid input: its status and safe outputs
#   cfik_solver_gradient_test  grad psi(q) vs central differences of the summed psi(q)
#   cfik_solver_property_test  random scenes: limits, velocity limits, brute-force geometry
#   cfik_solver_section52_test the paper's Section 5.2 example (Baxter right arm)
#   cfik_solver_worst_case_test the budget contract over bench/worst_case's corpus (both arms)
file(GLOB _solver_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(_src IN LISTS _solver_tests)
  get_filename_component(_name "${_src}" NAME_WE)
  cfik_add_gtest(cfik_solver_${_name} SOURCES ${_src} LIBS cfik_firmware LABELS unit)
endforeach()
# The worst-case corpus lives with its benchmarks (header-only; it reuses bench/ik_protocol and
# bench/track).
target_include_directories(cfik_solver_worst_case_test PRIVATE "${PROJECT_SOURCE_DIR}/bench/worst_case"
                           "${PROJECT_SOURCE_DIR}/bench/ik_protocol" "${PROJECT_SOURCE_DIR}/bench/track")
