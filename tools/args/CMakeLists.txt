# Command-line argument helpers shared by the programs (header-only).
add_library(cfik_args INTERFACE)
target_include_directories(cfik_args INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
