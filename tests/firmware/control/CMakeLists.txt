# Tests of the firmware control loop (firmware/include/cfik/control/control_loop.hpp): the cycle on
# a LoopbackBus and on fake buses / clocks, and the fixed-rate runner on a SimulatedClock.
# The loop sits on the HAL, so there is nothing to test without it.
if(NOT TARGET cfik_hal_loopback)
  return()
endif()
cfik_add_gtest(cfik_control_loop_test SOURCES control_loop_test.cpp
               LIBS cfik_firmware cfik_models cfik::hal_loopback LABELS unit)
