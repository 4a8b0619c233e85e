# Tests of the velocity-obstacle geometry (firmware/include/cfik/vo/).
#   cfik_vo_sphere_sphere_test   psi of sphere pairs: sign, value, gradients, overlap, degenerate
#   cfik_vo_box_test             psi of sphere vs box: sign, value, gradients, degenerate, float
#   cfik_vo_cylinder_test        psi of sphere vs cylinder: sign, value, gradients
#   cfik_vo_neighbour_test       the speed-aware neighbour region
# Case counts: 10^5 per shape for the sign tests in release, fewer in the sanitizer build
# (vo_testing.hpp).
cfik_add_gtest(cfik_vo_sphere_sphere_test SOURCES sphere_sphere_test.cpp LIBS cfik_firmware LABELS unit)
cfik_add_gtest(cfik_vo_box_test SOURCES static_test.cpp LIBS cfik_firmware LABELS unit
  ARGS --gtest_filter=SphereBox.*:SphereStatic.*)
cfik_add_gtest(cfik_vo_cylinder_test SOURCES static_test.cpp LIBS cfik_firmware LABELS unit
  ARGS --gtest_filter=SphereCylinder.*)
cfik_add_gtest(cfik_vo_neighbour_test SOURCES neighbour_test.cpp LIBS cfik_firmware LABELS unit)
