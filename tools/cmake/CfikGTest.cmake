# GoogleTest for the test suite: GTest::gtest, GTest::gtest_main, GTest::gmock, GTest::gmock_main.
#
# Native builds use the installed package (libgtest-dev, libgmock-dev). Cross builds set
# CFIK_GTEST_FROM_SOURCE (the ARM-Linux presets do) and compile Debian's arch-independent sources
# (package googletest, /usr/src/googletest) with the target compiler inside the build tree: no
# multiarch libgtest-dev:<arch> needed, the library always matches the compiler and flags, and
# it costs about half a minute on two cores.
option(CFIK_GTEST_FROM_SOURCE "Build GoogleTest from CFIK_GTEST_SOURCE_DIR instead of find_package" OFF)
set(CFIK_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "GoogleTest sources (Debian: googletest)")

if(CFIK_GTEST_FROM_SOURCE)
  if(NOT EXISTS "${CFIK_GTEST_SOURCE_DIR}/CMakeLists.txt")
    message(FATAL_ERROR "CFIK_GTEST_FROM_SOURCE: no GoogleTest sources in ${CFIK_GTEST_SOURCE_DIR} "
                        "(on Debian: apt-get install googletest)")
  endif()
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
  # SYSTEM: its headers are system headers for our targets, as the installed package's are.
  add_subdirectory("${CFIK_GTEST_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/_deps/googletest"
                   EXCLUDE_FROM_ALL SYSTEM)
else()
  find_package(GTest REQUIRED)
endif()
