# The simulated cell: scenario files, N arms on loopback buses, ground-truth clearance, reports.
find_package(yaml-cpp REQUIRED)
add_library(cfik_cell STATIC
  src/arm_registry.cpp src/cell.cpp src/free_floor.cpp src/geometry.cpp src/paths.cpp src/plots.cpp src/report.cpp src/scenario_loader.cpp
  src/models_baxter_right.cpp src/models_baxter_left.cpp src/models_iiwa7.cpp src/models_iiwa14.cpp)
target_include_directories(cfik_cell PUBLIC include PRIVATE src)
target_link_libraries(cfik_cell PUBLIC cfik_firmware cfik_hal_loopback cfik_hal_posix yaml-cpp)
target_compile_definitions(cfik_cell PRIVATE CFIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cfik_default_warnings(cfik_cell)
