add_library(cfik_hal_memory_bus STATIC memory_bus.cpp)
add_library(cfik::hal_memory_bus ALIAS cfik_hal_memory_bus)
target_include_directories(cfik_hal_memory_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cfik_hal_memory_bus PUBLIC cfik_hal)
cfik_strict_warnings(cfik_hal_memory_bus)
# Not checked for heap symbols on bare metal, unlike the loopback and CANopen archives: the
# in-process bus of the host tests allocates its queues once, at construction (new[]).
