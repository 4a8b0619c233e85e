# Tests of model_gen and of the generated kinematics headers.
#
#   model_gen_fk_check_values   generated FK vs the check values of robots.md
#   model_gen_fk_oracle         generated FK vs plain DH products written in the test; modified vs
#                               standard DH tables of the same arm
#   model_gen_fk_kdl            generated FK, Jacobian and sphere centres vs orocos KDL
#   model_gen_urdf_import       import-urdf of data/iiwa7.urdf: its FK and Jacobian vs iiwa7's DH
#   model_gen_jacobian_fd       geometric, point and sphere Jacobians vs central differences
#   model_gen_float_double      float vs double agreement (compiled with the strict warnings)
#   model_gen_sincos            detail::sincos (the generated FK's sin/cos) vs libm: max ulp error,
#                               out-of-range, Inf, NaN, signed zero (strict warnings)
#   model_gen_golden_iiwa7      the generated iiwa7.hpp is byte-identical to golden/iiwa7.hpp
#   model_gen_errors_py         malformed model files and URDFs: exit 2, FILE:LINE: FIELD: message
#   model_gen_codegen_py        generated code structure: unrolled, sin/cos once per joint
get_filename_component(_repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(_mg_src "${_repo}/model_gen")
file(GLOB _mg_gen_sources CONFIGURE_DEPENDS "${_mg_src}/*.py" "${_mg_src}/templates/*.j2")

# The test-only models, generated into this directory's build tree: the modified-DH tables of two
# arms, and the model that import-urdf writes for data/iiwa7.urdf. The URDF import runs from the
# source root with a relative path, so the imported YAML (and the header banner) holds no absolute
# path.
set(_urdf_yaml "${CMAKE_CURRENT_BINARY_DIR}/iiwa7_urdf.yaml")
add_custom_command(
  OUTPUT "${_urdf_yaml}"
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${_repo}" "PYTHONDONTWRITEBYTECODE=1"
          ${Python3_EXECUTABLE} -m model_gen import-urdf tests/model_gen/data/iiwa7.urdf
          --root iiwa_link_0 --tip iiwa_link_ee --name iiwa7_urdf -o "${_urdf_yaml}"
  WORKING_DIRECTORY "${_repo}"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/iiwa7.urdf" ${_mg_gen_sources}
  COMMENT "model_gen import-urdf: iiwa7_urdf.yaml"
  VERBATIM)
cfik_generate_models(model_gen_test_models
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated"
  MODELS "${CMAKE_CURRENT_SOURCE_DIR}/data/iiwa7_modified.yaml"
         "${CMAKE_CURRENT_SOURCE_DIR}/data/baxter_right_modified.yaml"
         "${_urdf_yaml}")

set(_mg_libs cfik_models model_gen_test_models Eigen3::Eigen)

cfik_add_gtest(model_gen_fk_check_values SOURCES fk_check_values_test.cpp LIBS ${_mg_libs} LABELS unit)
cfik_add_gtest(model_gen_urdf_import SOURCES urdf_import_test.cpp LIBS ${_mg_libs} LABELS unit)
# -Wpedantic (the strict warnings) makes the tests' precompiled header unusable: NO_PCH.
cfik_add_gtest(model_gen_sincos SOURCES sincos_test.cpp LIBS ${_mg_libs} LABELS unit NO_PCH)
cfik_strict_warnings(model_gen_sincos)

# The value oracles: thousands of configurations against independent references. They compare
# numbers, so the sanitizer build (CFIK_ORACLE_TESTS=OFF, the debug preset) leaves them to
# release and both ARM-Linux builds; there the generated code runs under ASan + UBSan through
# model_gen_fk_check_values, model_gen_sincos and the solver tests.
if(CFIK_ORACLE_TESTS)
  cfik_add_gtest(model_gen_fk_oracle SOURCES fk_oracle_test.cpp LIBS ${_mg_libs} LABELS unit)
  cfik_add_gtest(model_gen_jacobian_fd SOURCES jacobian_fd_test.cpp LIBS ${_mg_libs} LABELS unit)
  # The generated headers must stay clean under the firmware's warnings, for float and double.
  cfik_add_gtest(model_gen_float_double SOURCES float_double_test.cpp LIBS ${_mg_libs} LABELS unit NO_PCH)
  cfik_strict_warnings(model_gen_float_double)
  if(CFIK_WITH_KDL)
    find_package(orocos_kdl REQUIRED)
    cfik_add_gtest(model_gen_fk_kdl SOURCES fk_kdl_test.cpp LIBS ${_mg_libs} ${orocos_kdl_LIBRARIES} LABELS unit)
    target_include_directories(model_gen_fk_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  endif()
endif()

# Golden drift test: the build's generated iiwa7.hpp and a fresh generation must both equal the
# reviewed golden/iiwa7.hpp byte for byte.
add_test(NAME model_gen_golden_iiwa7
  COMMAND ${CMAKE_COMMAND}
          "-DPYTHON=${Python3_EXECUTABLE}"
          "-DSOURCE_DIR=${_repo}"
          "-DMODEL=${_repo}/model_gen/models/iiwa7.yaml"
          "-DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/iiwa7.hpp"
          "-DBUILT=${CMAKE_BINARY_DIR}/generated/cfik/model/iiwa7.hpp"
          "-DFRESH_DIR=${CMAKE_CURRENT_BINARY_DIR}/golden_fresh"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake")
set_tests_properties(model_gen_golden_iiwa7 PROPERTIES LABELS unit TIMEOUT 60)

# Python tests (stdlib unittest only; they start the generator with the same interpreter).
foreach(_py IN ITEMS errors codegen linalg)
  add_test(NAME model_gen_${_py}_py
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONDONTWRITEBYTECODE=1"
            ${Python3_EXECUTABLE} -m unittest -v test_model_gen_${_py}
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(model_gen_${_py}_py PROPERTIES LABELS unit TIMEOUT 120)
endforeach()
