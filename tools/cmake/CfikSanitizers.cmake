# ASan + UBSan for the debug preset. Applied globally so every target and test links them.
if(CFIK_SANITIZE)
  # UBSan without its five memory-access checks (null, pointer-overflow, alignment, object-size,
  # vptr). They instrument every load and store, and on the Eigen-heavy code they were 44% of this
  # build's compile time (tests/firmware/control/control_loop_test.cpp at GCC 12 -O1: 57.7 s with
  # every check, 32.8 s without these five, 32.5 s for ASan alone; dropping any one or three of
  # them saved under 7%, because each of the others instruments the same accesses). What they
  # find here is covered: ASan reports the invalid accesses themselves, and for Eigen's types
  # Eigen's own unaligned-array assertion stays on (no NDEBUG). The arithmetic checks (signed
  # overflow, shifts, division, bounds, float-cast, bool and enum values, unreachable, return)
  # stay. The HAL's byte-level code keeps all of UBSan (hal/CMakeLists.txt).
  add_compile_options(-fsanitize=address,undefined
                      -fno-sanitize=null,pointer-overflow,alignment,object-size,vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 at -O1 with the sanitizers reports -Wmaybe-uninitialized inside Eigen's fixed-size
  # assignment (e.g. `const Mat3<S> R_OB = X_BO.R.transpose();`, vo/swept.hpp), where every
  # coefficient is written before it is read. It stays a warning here; the release build keeps
  # it an error (-Werror on firmware), and UBSan/ASan check the run itself.
  add_compile_options(-Wno-error=maybe-uninitialized)
endif()
