# The product's models: one generated header each, in build/<preset>/generated/cfik/model/.
include(CfikModels)

execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import yaml, jinja2"
  RESULT_VARIABLE _cfik_py_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT _cfik_py_ok EQUAL 0)
  message(FATAL_ERROR "model_gen needs python3 with PyYAML and Jinja2 (${Python3_EXECUTABLE}); "
                      "on Debian: apt-get install python3-yaml python3-jinja2")
endif()

set(CFIK_MODELS baxter_right baxter_left baxter_body human iiwa7 iiwa14)
set(_files)
foreach(_m IN LISTS CFIK_MODELS)
  list(APPEND _files "${CMAKE_CURRENT_SOURCE_DIR}/models/${_m}.yaml")
endforeach()
cfik_generate_models(cfik_models OUTPUT_DIR "${CMAKE_BINARY_DIR}/generated" MODELS ${_files})
