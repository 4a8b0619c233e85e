# cfik_bench_track: Google Benchmark cases for Solver::track / solve with 0-38 obstacle spheres.
add_executable(cfik_bench_track track_bench.cpp)
target_link_libraries(cfik_bench_track PRIVATE cfik_firmware benchmark::benchmark)
# Reuses the protocol's query set (cases.hpp, rng.hpp, robots.hpp).
target_include_directories(cfik_bench_track PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../ik_protocol")
cfik_default_warnings(cfik_bench_track)
set_target_properties(cfik_bench_track PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
