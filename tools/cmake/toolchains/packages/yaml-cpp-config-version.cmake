# Version of the target's libyaml-cpp.so.X.Y.Z (see yaml-cpp-config.cmake); compatible with any
# request of the same major version that is not newer.
file(GLOB _cfik_yaml_libs "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libyaml-cpp.so.*.*.*")
set(PACKAGE_VERSION "0")
if(_cfik_yaml_libs)
  list(SORT _cfik_yaml_libs)
  list(GET _cfik_yaml_libs -1 _cfik_yaml_lib)
  string(REGEX REPLACE ".*libyaml-cpp\\.so\\." "" PACKAGE_VERSION "${_cfik_yaml_lib}")
endif()
string(REGEX REPLACE "\\..*" "" _cfik_yaml_major "${PACKAGE_VERSION}")
set(PACKAGE_VERSION_COMPATIBLE FALSE)
if(NOT PACKAGE_FIND_VERSION OR
   (PACKAGE_VERSION VERSION_GREATER_EQUAL PACKAGE_FIND_VERSION AND
    PACKAGE_FIND_VERSION_MAJOR EQUAL _cfik_yaml_major))
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
endif()
if(PACKAGE_VERSION VERSION_EQUAL PACKAGE_FIND_VERSION)
  set(PACKAGE_VERSION_EXACT TRUE)
endif()
