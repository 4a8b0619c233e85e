# Tests of the velocity-obstacle geometry (firmware/include/cfik/vo/).
#   cfik_vo_sphere_sphere_test   psi of sphere pairs: sign, value, gradients, overlap, degenerate
#   cfik_vo_box_test             psi of sphere vs box: sign, value, gradients, degenerate, float
#   cfik_vo_cylinder_test        psi of sphere vs cylinder: sign, value, gradients
#   cfik_vo_neighbour_test       the speed-aware neighbour region
# The box and cylinder tests are two ctest tests on one binary (static_test.cpp, compiled once).
# Case counts: 10^5 per shape for the sign tests in release, fewer in the sanitizer build and
# under qemu-user (vo_testing.hpp).
cfik_add_gtest(cfik_vo_sphere_sphere_test SOURCES sphere_sphere_test.cpp LIBS cfik_firmware LABELS unit)
# Debian 12's aarch64-linux-gnu-g++ 12.2 stops with an internal compiler error (in
# vect_transform_reduction, tree-vect-loop.cc:7457) in SphereSphere.SignMatchesSampledMembership
# at -O3; without the loop vectorizer the file compiles. This file only (until 2026-12-18 the
# toolchain file turned it off for every file, the firmware included), and without the shared
# precompiled header: GCC restores the optimisation options saved in a PCH, so with it the
# file's own -fno-tree-loop-vectorize has no effect. Remove with GCC >= 13.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(sphere_sphere_test.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-loop-vectorize
                              SKIP_PRECOMPILE_HEADERS ON)
endif()
cfik_add_gtest_binary(cfik_vo_static_tests SOURCES static_test.cpp LIBS cfik_firmware)
cfik_add_gtest_cases(cfik_vo_box_test TARGET cfik_vo_static_tests FILTER SphereBox.*:SphereStatic.*
                     LABELS unit)
cfik_add_gtest_cases(cfik_vo_cylinder_test TARGET cfik_vo_static_tests FILTER SphereCylinder.*
                     LABELS unit)
cfik_add_gtest(cfik_vo_neighbour_test SOURCES neighbour_test.cpp LIBS cfik_firmware LABELS unit)
cfik_add_gtest_cases_cover(cfik_vo_static_tests_all_selected TARGET cfik_vo_static_tests
                           FILTERS SphereBox.*:SphereStatic.* SphereCylinder.*)
