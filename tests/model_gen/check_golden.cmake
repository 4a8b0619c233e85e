# Golden drift test (ctest: model_gen_golden_iiwa7), run with cmake -P.
#
# Inputs (-D): PYTHON, SOURCE_DIR (repository root), MODEL (iiwa7.yaml), GOLDEN (the reviewed
# tests/model_gen/golden/iiwa7.hpp), BUILT (the header the build generated), FRESH_DIR (scratch).
#
# Passes when a fresh generation of MODEL and the build's header are both byte-identical to the
# golden header. A mismatch means the generator, its templates or the model file changed the
# generated code: review the diff, then update the golden copy.
foreach(_v PYTHON SOURCE_DIR MODEL GOLDEN BUILT FRESH_DIR)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "check_golden.cmake: -D${_v}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${FRESH_DIR}")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1"
          "${PYTHON}" -m model_gen generate "${MODEL}" -o "${FRESH_DIR}"
  RESULT_VARIABLE _rc
  ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "model_gen failed (${_rc}) on ${MODEL}:\n${_err}")
endif()
get_filename_component(_model_name "${MODEL}" NAME_WE)
set(_fresh "${FRESH_DIR}/${_model_name}.hpp")

file(RELATIVE_PATH _golden_rel "${SOURCE_DIR}" "${GOLDEN}")
file(RELATIVE_PATH _built_rel "${SOURCE_DIR}" "${BUILT}")
find_program(_diff diff)

set(_failed FALSE)
foreach(_candidate "${_fresh}" "${BUILT}")
  if(NOT EXISTS "${_candidate}")
    message(NOTICE "missing ${_candidate} (build the project first)")
    set(_failed TRUE)
    continue()
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${GOLDEN}" "${_candidate}" RESULT_VARIABLE _same)
  if(_same EQUAL 0)
    message(STATUS "identical to ${_golden_rel}: ${_candidate}")
    continue()
  endif()
  set(_failed TRUE)
  message(NOTICE "\nGenerated header differs from the golden copy\n"
                 "  golden:    ${GOLDEN}\n"
                 "  generated: ${_candidate}\n"
                 "First lines of the difference:")
  if(_diff)
    # Straight to the test's output (not through message(), which would reflow the lines).
    execute_process(COMMAND "${_diff}" -u "${GOLDEN}" "${_candidate}" COMMAND head -n 60)
  endif()
  message(NOTICE
    "\nThe generator, its templates or the model file changed the generated code.\n"
    "See the whole difference with\n"
    "  diff -u ${_golden_rel} ${_built_rel}\n"
    "If the change is intended, review the new header and update the golden copy (from the\n"
    "source root, after building):\n"
    "  cp ${_built_rel} ${_golden_rel}\n"
    "e.g. for the release preset:\n"
    "  cp build/release/generated/cfik/model/${_model_name}.hpp tests/model_gen/golden/\n")
endforeach()

if(NOT _failed)
  # The byte-for-byte equality above is only meaningful if the banner is reproducible.
  file(STRINGS "${GOLDEN}" _banner LIMIT_COUNT 4)
  string(REGEX MATCH "[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]" _date "${_banner}")
  string(FIND "${_banner}" "${SOURCE_DIR}" _abs)
  if(_date OR NOT _abs EQUAL -1)
    message(NOTICE "the golden banner holds a date or an absolute path: ${_banner}")
    set(_failed TRUE)
  endif()
  file(SHA256 "${MODEL}" _sha)
  if(NOT _banner MATCHES "model sha256: ${_sha}")
    message(NOTICE "the golden banner does not carry the sha256 of ${MODEL} (${_sha})")
    set(_failed TRUE)
  endif()
endif()

if(_failed)
  message(FATAL_ERROR "golden drift test failed: ${_golden_rel}")
endif()
