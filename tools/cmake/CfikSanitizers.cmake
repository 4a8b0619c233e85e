# ASan + UBSan for the debug preset. Applied globally so every target and test links them.
if(CFIK_SANITIZE)
  # UBSan without its five checks on pointers and object accesses (null, pointer-overflow,
  # alignment, object-size, vptr). They instrument every load, store and member access, and on
  # the Eigen-heavy code they were 44% of this build's compile time
  # (tests/firmware/control/control_loop_test.cpp at GCC 12 -O1: 57.7 s with all of UBSan, 32.8 s
  # without these five, 32.5 s for ASan alone; without null and pointer-overflow only 46.9 s,
  # without the other three only 53.9 s: each group instruments the same accesses as the other).
  # What they would find here is covered: ASan
  # reports the invalid accesses themselves, Eigen's own unaligned-array assertion stays on (no
  # NDEBUG), and the firmware has no virtual functions. The other checks stay (signed overflow,
  # shifts, integer division, array bounds, bool and enum values, unreachable, missing return,
  # VLA bounds, nonnull attributes, builtins). The HAL's libraries keep all of UBSan
  # (hal/CMakeLists.txt).
  # One list for both places: off here, back on for the HAL.
  set(CFIK_UBSAN_ACCESS_CHECKS "null,pointer-overflow,alignment,object-size,vptr")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=${CFIK_UBSAN_ACCESS_CHECKS}
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
