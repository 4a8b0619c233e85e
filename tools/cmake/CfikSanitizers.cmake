# ASan + UBSan for the debug preset. Applied globally so every target and test links them.
if(CFIK_SANITIZE)
  # Without UBSan's alignment check: on the Eigen-heavy code it was 40% of this build's compile
  # time (tests/firmware/control/control_loop_test.cpp: 54 s with it, 33 s without, GCC 12 -O1),
  # and for Eigen's types it repeats Eigen's own unaligned-array assertion, which this build
  # keeps (no NDEBUG). The HAL's byte-level code keeps the check (hal/CMakeLists.txt).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 at -O1 with the sanitizers reports -Wmaybe-uninitialized inside Eigen's fixed-size
  # assignment (e.g. `const Mat3<S> R_OB = X_BO.R.transpose();`, vo/swept.hpp), where every
  # coefficient is written before it is read. It stays a warning here; the release build keeps
  # it an error (-Werror on firmware), and UBSan/ASan check the run itself.
  add_compile_options(-Wno-error=maybe-uninitialized)
endif()
