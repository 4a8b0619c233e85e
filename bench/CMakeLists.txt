# The programs' strict argument parsing lives with the tools (tools/args); a build without the
# tools (CFIK_BUILD_TOOLS=OFF) still needs it here.
if(NOT TARGET cfik_args)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/args ${CMAKE_CURRENT_BINARY_DIR}/args)
endif()
# Each sub-folder owns its targets; every one with a CMakeLists.txt is added.
cfik_add_subdirectories()
