# cfik_ik_protocol: the TRAC-IK protocol benchmark (cfik vs KDL NR_JL and LMA), and its smoke
# test. KDL is a benchmark peer only (never linked into firmware).
find_package(orocos_kdl REQUIRED)

add_executable(cfik_ik_protocol main.cpp)
target_link_libraries(cfik_ik_protocol PRIVATE cfik_firmware cfik_args ${orocos_kdl_LIBRARIES})
target_include_directories(cfik_ik_protocol PRIVATE ${orocos_kdl_INCLUDE_DIRS})
cfik_default_warnings(cfik_ik_protocol)
set_target_properties(cfik_ik_protocol PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# Smoke test: the CSV interface only (header + 12 rows); no timing assertions.
if(CFIK_BUILD_TESTS)
  add_test(NAME cfik_ik_protocol_smoke
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:cfik_ik_protocol>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_csv.cmake)
  set_tests_properties(cfik_ik_protocol_smoke PROPERTIES LABELS "bench-smoke" TIMEOUT 120)
endif()
