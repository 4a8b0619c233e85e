# cfik_generate_models(<target> OUTPUT_DIR <dir> MODELS <file.yaml>...)
# Generates one header per model file at build time into <dir>/cfik/model/<name>.hpp and makes
# <target> an INTERFACE library that puts <dir> on the include path. The generator's sources and
# templates are dependencies, so editing any of them regenerates the headers.
set(CFIK_MODEL_GEN_DIR "${CMAKE_CURRENT_LIST_DIR}/../../model_gen" CACHE INTERNAL "")

function(cfik_generate_models target)
  cmake_parse_arguments(G "" "OUTPUT_DIR" "MODELS" ${ARGN})
  file(GLOB _gen_sources CONFIGURE_DEPENDS
       "${CFIK_MODEL_GEN_DIR}/*.py" "${CFIK_MODEL_GEN_DIR}/templates/*.j2")
  get_filename_component(_pkg_parent "${CFIK_MODEL_GEN_DIR}" DIRECTORY)
  set(_headers)
  foreach(_model IN LISTS G_MODELS)
    get_filename_component(_name "${_model}" NAME_WE)
    set(_out "${G_OUTPUT_DIR}/cfik/model/${_name}.hpp")
    add_custom_command(
      OUTPUT "${_out}"
      COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${_pkg_parent}" "PYTHONDONTWRITEBYTECODE=1"
              ${Python3_EXECUTABLE} -m model_gen generate "${_model}" --expect-name "${_name}"
              -o "${G_OUTPUT_DIR}/cfik/model"
      DEPENDS "${_model}" ${_gen_sources}
      COMMENT "model_gen: ${_name}.hpp"
      VERBATIM)
    list(APPEND _headers "${_out}")
  endforeach()
  add_custom_target(${target}_headers ALL DEPENDS ${_headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_headers)
  target_include_directories(${target} INTERFACE "${G_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE Eigen3::Eigen)
endfunction()
