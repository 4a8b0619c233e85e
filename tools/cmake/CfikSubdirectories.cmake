# cfik_add_subdirectories(): add_subdirectory() for every sub-folder of the current source
# directory that has a CMakeLists.txt, in name order. The folders that hold one folder per unit
# (tools/, bench/, tests/ and some of tests/) use it, so a new unit needs no edit of its parent.
function(cfik_add_subdirectories)
  file(GLOB _dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(_d IN LISTS _dirs)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_d} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt)
      add_subdirectory(${_d})
    endif()
  endforeach()
endfunction()
