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
