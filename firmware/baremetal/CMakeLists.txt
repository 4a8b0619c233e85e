# The bare-metal step program: one CFIK step of the iiwa7 on a fixed scene (step_program.cpp).
#   cfik_step_program   the logic, built with the firmware's strict warnings
#   cfik_m7_step        cortex-m7 toolchain only: the QEMU mps2-an500 image cfik_m7_step.elf,
#                       checked for heap/exception symbols after linking (CfikBaremetal.cmake)
#   cfik_step_host      every other build with CFIK_BUILD_PROGRAMS: the same logic printing to
#                       stdout, the reference that tools/cross-test compares the Cortex-M7 output
#                       against (and, under qemu-user, the ARM-Linux builds' own cfik_step_host)
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic" AND NOT CFIK_BUILD_PROGRAMS)
  return()
endif()
add_library(cfik_step_program STATIC console.cpp step_program.cpp)
target_include_directories(cfik_step_program PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(cfik_step_program PUBLIC cfik_firmware)
cfik_strict_warnings(cfik_step_program)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(CfikBaremetal)
  cfik_baremetal_executable(cfik_m7_step
    LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld"
    SOURCES startup_m7.cpp semihosting.cpp main_m7.cpp
    LIBS cfik_step_program)
  cfik_strict_warnings(cfik_m7_step)
else()
  add_executable(cfik_step_host main_host.cpp)
  target_link_libraries(cfik_step_host PRIVATE cfik_step_program)
  cfik_strict_warnings(cfik_step_host)
endif()
