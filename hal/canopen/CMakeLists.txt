# CiA 301 / CiA 402 as pure functions over integers: no OS, no heap, no state.
add_library(cfik_hal_canopen STATIC
  codec_status.cpp
  cob_id.cpp
  cia402.cpp
  cia402_drive.cpp
  nmt.cpp
  emcy.cpp
  pdo.cpp
  units.cpp
  csp_master.cpp)
add_library(cfik::hal_canopen ALIAS cfik_hal_canopen)
target_include_directories(cfik_hal_canopen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfik_hal_canopen PUBLIC cfik_hal)
cfik_strict_warnings(cfik_hal_canopen)
# Bare metal: the heap/exception symbol check on the archive (CfikBaremetal.cmake). The
# interfaces' virtual destructors do not reference operator delete there (CFIK_HAL_NO_HEAP,
# cfik_hal/interface_delete.hpp).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(CfikBaremetal)
  cfik_baremetal_check_no_heap(cfik_hal_canopen)
endif()
