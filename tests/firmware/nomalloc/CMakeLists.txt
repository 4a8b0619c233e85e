# The no-heap proof of the solver and the control loop: hooks on every allocation entry point
# plus Eigen's runtime guard around thousands of solve/track calls on full scenes and the loop's
# cycles on the loopback bus. Single-threaded.
#
# Not in the sanitizer build: ASan owns malloc there, so only the operator new hooks and Eigen's
# guard would count, and the proof is the release build's and both ARM-Linux builds' run (they
# replace the malloc family too). It was the debug build's second-largest unit (190 s of CPU).
if(CFIK_SANITIZE)
  return()
endif()
cfik_add_gtest(cfik_test_nomalloc
  SOURCES nomalloc_test.cpp alloc_hooks.cpp
  LIBS cfik_firmware cfik::hal_loopback
  LABELS nomalloc
  TIMEOUT 120
  NO_PCH)  # EIGEN_RUNTIME_NO_MALLOC must reach Eigen's headers
target_compile_definitions(cfik_test_nomalloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
# The counting hooks must see the allocations the compiler could otherwise fold away.
target_compile_options(cfik_test_nomalloc PRIVATE -fno-builtin-malloc -fno-builtin-free)
