# Bare-metal builds for the cortex-m7 toolchain (tools/cmake/toolchains/cortex-m7.cmake).
#
# cfik_baremetal_executable(<name> LINKER_SCRIPT <file.ld> SOURCES <files>... [LIBS <targets>...])
#   A bare-metal program <name>.elf linked with its own startup and linker script, a map file
#   next to it, and two post-build steps:
#   - the heap/exception check: the build fails if the image defines or references any
#     allocation, C++ exception, unwinding or std::terminate symbol
#     (tools/cmake/CfikCheckNoHeap.cmake, run with `nm`; it sees what the image keeps after
#     --gc-sections);
#   - the size report (`size` of the ELF, also written to <name>.size.txt).
#
# cfik_baremetal_check_no_heap(<target>)
#   The same check as a post-build step of a static library: nm lists every member, so it also
#   covers code that no image links (firmware/CMakeLists.txt runs it on cfik_firmware_check).
find_program(CFIK_BAREMETAL_SIZE NAMES arm-none-eabi-size)

function(cfik_baremetal_executable name)
  cmake_parse_arguments(B "" "LINKER_SCRIPT" "SOURCES;LIBS" ${ARGN})
  if(NOT CMAKE_NM OR NOT CFIK_BAREMETAL_SIZE)
    message(FATAL_ERROR "cfik_baremetal_executable: arm-none-eabi-nm / -size not found (gcc-arm-none-eabi)")
  endif()
  add_executable(${name} ${B_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${B_LINKER_SCRIPT}")
  target_link_libraries(${name} PRIVATE ${B_LIBS})
  target_link_options(${name} PRIVATE
    "-T${B_LINKER_SCRIPT}" "-Wl,-Map=$<TARGET_FILE:${name}>.map" "-Wl,--print-memory-usage")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} "-DNM=${CMAKE_NM}" "-DELF=$<TARGET_FILE:${name}>"
            -P "${CFIK_BAREMETAL_CHECK_SCRIPT}"
    COMMAND ${CFIK_BAREMETAL_SIZE} "$<TARGET_FILE:${name}>"
    COMMAND ${CFIK_BAREMETAL_SIZE} "$<TARGET_FILE:${name}>" > "$<TARGET_FILE:${name}>.size.txt"
    COMMENT "${name}: no-heap/no-exception symbol check and size"
    VERBATIM)
endfunction()

function(cfik_baremetal_check_no_heap target)
  if(NOT CMAKE_NM)
    message(FATAL_ERROR "cfik_baremetal_check_no_heap: arm-none-eabi-nm not found (gcc-arm-none-eabi)")
  endif()
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} "-DNM=${CMAKE_NM}" "-DELF=$<TARGET_FILE:${target}>"
            -P "${CFIK_BAREMETAL_CHECK_SCRIPT}"
    COMMENT "${target}: no-heap/no-exception symbol check"
    VERBATIM)
endfunction()

set(CFIK_BAREMETAL_CHECK_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/CfikCheckNoHeap.cmake" CACHE INTERNAL "")
