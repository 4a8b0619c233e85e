# HAL unit tests; the folders mirror hal/. Each binary is one ctest test (label: unit).
if(NOT TARGET cfik_hal)
  return()
endif()

# Counts heap allocations so tests can assert that real-time paths allocate nothing.
add_library(cfik_hal_test_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(cfik_hal_test_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cfik_default_warnings(cfik_hal_test_alloc_counter)

cfik_add_gtest(hal_test_joint_bus SOURCES test_joint_bus.cpp LIBS cfik::hal)
cfik_add_gtest(hal_test_loopback_bus SOURCES loopback/test_loopback_bus.cpp
               LIBS cfik::hal_loopback cfik_hal_test_alloc_counter)
cfik_add_gtest(hal_test_cia402_state_machine SOURCES canopen/test_cia402_state_machine.cpp
               LIBS cfik::hal_canopen)
cfik_add_gtest(hal_test_canopen_codec SOURCES canopen/test_canopen_codec.cpp LIBS cfik::hal_canopen)
cfik_add_gtest(hal_test_units SOURCES canopen/test_units.cpp LIBS cfik::hal_canopen)
cfik_add_gtest(hal_test_memory_bus SOURCES memory_bus/test_memory_bus.cpp
               LIBS cfik::hal_memory_bus cfik_hal_test_alloc_counter)
if(TARGET cfik_hal_socketcan)
  cfik_add_gtest(hal_test_socketcan_unavailable SOURCES socketcan/test_socketcan_unavailable.cpp
                 LIBS cfik::hal_socketcan)
  cfik_add_gtest(hal_test_socketcan_frames SOURCES socketcan/test_frame_conversion.cpp LIBS cfik::hal_socketcan)
  target_include_directories(hal_test_socketcan_frames PRIVATE ${PROJECT_SOURCE_DIR}/hal/socketcan)
endif()
# The interfaces' operator delete (cfik_hal/interface_delete.hpp): the hosted build's, and the
# heap-free build's trap, which needs a binary of its own (CFIK_HAL_NO_HEAP differs).
cfik_add_gtest(hal_test_interface_delete SOURCES interface_delete/test_hosted.cpp LIBS cfik::hal)
cfik_add_gtest(hal_test_interface_delete_trap SOURCES interface_delete/test_trap.cpp LIBS cfik::hal)
