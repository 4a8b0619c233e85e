# cfik_bench_kinematics: generated kinematics vs orocos KDL (FK, FK + Jacobian, sphere centres and
# their Jacobians) for Baxter's right arm and the iiwa 7. Build with the `bench` preset; the
# command and the results are in docs/benchmarks.md. KDL is a benchmark peer only (never firmware).
if(NOT CFIK_WITH_KDL)
  message(STATUS "bench/kinematics: CFIK_WITH_KDL is OFF, cfik_bench_kinematics is not built")
  return()
endif()
find_package(orocos_kdl REQUIRED)

add_executable(cfik_bench_kinematics kinematics_bench.cpp)
target_link_libraries(cfik_bench_kinematics PRIVATE cfik_models Eigen3::Eigen benchmark::benchmark
                      ${orocos_kdl_LIBRARIES})
# kdl_reference.hpp (the KDL chain and sphere path) is shared with tests/model_gen, where
# model_gen_fk_kdl checks it against the generated code.
target_include_directories(cfik_bench_kinematics PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../../tests/model_gen")
target_include_directories(cfik_bench_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
cfik_default_warnings(cfik_bench_kinematics)
