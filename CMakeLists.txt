# cfik: real-time collision-free inverse kinematics for several redundant arms.
# Dependency order is the directory order: model_gen -> firmware -> hal -> tools; tests and
# bench sit on top.
cmake_minimum_required(VERSION 3.25)
project(cfik VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake")

option(CFIK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CFIK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CFIK_BUILD_TOOLS "Build the command-line tools (cfik_run, cfik_sweep, drive sim)" ON)
option(CFIK_BUILD_HAL "Build the HAL backends" ON)
# OFF: only the libraries and the tests; no cfik_run, cfik_sweep, cfik_drive_sim, cfik_can_run,
# cfik_step_host (the debug preset: none of its tests runs them). cfik_can_replay stays: a unit
# test runs it.
option(CFIK_BUILD_PROGRAMS "Build the command-line programs (with CFIK_BUILD_TOOLS, and the host step program)" ON)
option(CFIK_FUZZ "Build the libFuzzer target (host clang++) and its test, label fuzz" ON)
option(CFIK_FIRMWARE_CHECK "Compile every firmware header with the strict warnings as errors (cfik_firmware_check)" ON)
option(CFIK_ORACLE_TESTS "Build the kinematics value oracles (plain DH, KDL, finite differences, float vs double; tests/model_gen)" ON)
option(CFIK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CFIK_WITH_KDL "Use orocos KDL as a test oracle and benchmark peer (never in firmware)" ON)

include(CfikSubdirectories)
include(CfikWarnings)
include(CfikSanitizers)
include(CfikTesting)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# model_gen and the Python tests need PyYAML and Jinja2. tools/demo and tools/test install them as
# Debian packages, which only the system interpreter sees; a python3 earlier on PATH (pyenv, a
# venv) may not have them. So the system one is preferred; -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(model_gen)
add_subdirectory(firmware)
add_subdirectory(firmware/baremetal)
if(CFIK_BUILD_HAL)
  add_subdirectory(hal)
endif()
if(CFIK_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(CFIK_BUILD_TESTS)
  enable_testing()
  include(CfikGTest)
  add_subdirectory(tests)
endif()
if(CFIK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
