# The programs' strict argument parsing lives with the tools (tools/args); a build without the
# tools (CFIK_BUILD_TOOLS=OFF) still needs it here.
if(NOT TARGET cfik_args)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/args ${CMAKE_CURRENT_BINARY_DIR}/args)
endif()
# Each sub-folder owns its targets; add one here when it exists.
file(GLOB _cfik_subdirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d IN LISTS _cfik_subdirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_d} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
