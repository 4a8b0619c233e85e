# The hardware-abstraction layer, in dependency order:
#   cfik_hal             (INTERFACE) the OS-free interfaces: JointBus, CanFrame, CanTransport
#   cfik_hal_loopback    simulated joint bus (commands become states after one cycle)
#   cfik_hal_canopen     CiA 301 / CiA 402 as pure functions over integers
#   cfik_hal_memory_bus  in-process CAN transport for unit tests (allocates at construction)
#   cfik_hal_socketcan   Linux SocketCAN transport (OS code; Linux only)
#   cfik_hal_posix       the POSIX monotonic clock (OS code; header-only)
# Consumers link the cfik::hal* aliases.
add_library(cfik_hal INTERFACE)
add_library(cfik::hal ALIAS cfik_hal)
target_include_directories(cfik_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(cfik_hal INTERFACE cxx_std_17)

# The sanitizer build turns UBSan's memory-access checks off for the Eigen-heavy code
# (tools/cmake/CfikSanitizers.cmake); the HAL's libraries keep them: their frame and
# object-dictionary code works on bytes, where a misaligned or wrapped access would hide.
if(CFIK_SANITIZE)
  add_compile_options(-fsanitize=${CFIK_UBSAN_ACCESS_CHECKS})
endif()

add_subdirectory(loopback)
add_subdirectory(canopen)
add_subdirectory(memory_bus)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(socketcan)
  add_subdirectory(posix)
endif()
