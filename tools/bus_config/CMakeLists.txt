# The CANopen bus configuration loader (YAML; tools only, never in hal/ or firmware/).
find_package(yaml-cpp REQUIRED)
add_library(cfik_bus_config STATIC src/bus_config.cpp)
target_include_directories(cfik_bus_config PUBLIC include)
target_link_libraries(cfik_bus_config PUBLIC cfik_hal_canopen yaml-cpp)
cfik_default_warnings(cfik_bus_config)
