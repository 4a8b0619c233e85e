# The real-time core: header-only templates over the generated models (Eigen + generated code
# only). `cfik_firmware` is what users link; `cfik_firmware_check` compiles every header with the
# strict warnings as errors for a few concrete arms (the control loop included).
add_library(cfik_firmware INTERFACE)
target_include_directories(cfik_firmware INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cfik_firmware INTERFACE cfik_models Eigen3::Eigen)
target_compile_definitions(cfik_firmware INTERFACE EIGEN_MPL2_ONLY)

file(GLOB _cfik_fw_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# A compile-only check (nothing links it). CFIK_FIRMWARE_CHECK=OFF in the debug preset (build
# time: it checks the same sources as release) and in aarch64 (LP64 like the host); release and
# armhf (ILP32, the stricter -Wconversion test) run it.
if(_cfik_fw_sources AND CFIK_FIRMWARE_CHECK)
  add_library(cfik_firmware_check STATIC ${_cfik_fw_sources})
  target_link_libraries(cfik_firmware_check PUBLIC cfik_firmware)
  # The control loop (cfik/control/) sits on the HAL's OS-free interfaces (header-only).
  target_include_directories(cfik_firmware_check PRIVATE "${PROJECT_SOURCE_DIR}/hal/include")
  target_compile_options(cfik_firmware_check PRIVATE -fno-exceptions -fno-rtti)
  cfik_strict_warnings(cfik_firmware_check)
  # Bare metal: the heap/exception symbol check on this archive too (every member: solve(),
  # float and the ControlLoop, which the step image does not link; CfikBaremetal.cmake).
  if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    include(CfikBaremetal)
    cfik_baremetal_check_no_heap(cfik_firmware_check)
  endif()
endif()
