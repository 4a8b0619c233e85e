add_library(cfik_hal_loopback STATIC loopback_bus.cpp)
add_library(cfik::hal_loopback ALIAS cfik_hal_loopback)
target_include_directories(cfik_hal_loopback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfik_hal_loopback PUBLIC cfik_hal)
cfik_strict_warnings(cfik_hal_loopback)
# Bare metal: the heap/exception symbol check on the archive (CfikBaremetal.cmake). The
# interfaces' virtual destructors do not reference operator delete there (CFIK_HAL_NO_HEAP,
# cfik_hal/interface_delete.hpp).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(CfikBaremetal)
  cfik_baremetal_check_no_heap(cfik_hal_loopback)
endif()
