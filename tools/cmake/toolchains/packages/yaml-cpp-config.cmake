# find_package(yaml-cpp) for the ARM-Linux cross builds (CfikLinuxCross.cmake points yaml-cpp_DIR
# here). Debian's libyaml-cpp-dev cannot be installed for a second architecture (its amd64, arm64
# and armhf packages conflict), but the runtime library libyaml-cpp0.7:<arch> can (Multi-Arch:
# same, so always the same version as the host's), and the headers are the same for every
# architecture. This file pairs the target's shared library with the host's headers, as the
# imported target `yaml-cpp` that upstream's config defines.
# Needs: libyaml-cpp-dev (host) and libyaml-cpp0.7:<arch>.
if(TARGET yaml-cpp)
  return()
endif()
set(yaml-cpp_FOUND FALSE)
file(GLOB _cfik_yaml_libs "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libyaml-cpp.so.*.*")
if(NOT _cfik_yaml_libs OR NOT EXISTS "/usr/include/yaml-cpp/yaml.h")
  set(yaml-cpp_NOT_FOUND_MESSAGE
      "needs /usr/include/yaml-cpp (apt-get install libyaml-cpp-dev) and "
      "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libyaml-cpp.so.* (dpkg --add-architecture; "
      "apt-get install libyaml-cpp0.7:<arch>)")
  return()
endif()
list(SORT _cfik_yaml_libs)
list(GET _cfik_yaml_libs -1 _cfik_yaml_lib)
# Only yaml-cpp's headers on the include path, never the host's whole /usr/include.
set(_cfik_yaml_inc "${CMAKE_BINARY_DIR}/_deps/yaml-cpp-include")
if(NOT EXISTS "${_cfik_yaml_inc}/yaml-cpp")
  file(MAKE_DIRECTORY "${_cfik_yaml_inc}")
  file(CREATE_LINK /usr/include/yaml-cpp "${_cfik_yaml_inc}/yaml-cpp" SYMBOLIC)
endif()
add_library(yaml-cpp SHARED IMPORTED)
set_target_properties(yaml-cpp PROPERTIES
  IMPORTED_LOCATION "${_cfik_yaml_lib}"
  IMPORTED_NO_SONAME FALSE
  INTERFACE_INCLUDE_DIRECTORIES "${_cfik_yaml_inc}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_cfik_yaml_inc}")
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
set(YAML_CPP_LIBRARIES yaml-cpp)
set(YAML_CPP_INCLUDE_DIR "${_cfik_yaml_inc}")
set(yaml-cpp_FOUND TRUE)
