# Each sub-folder owns its targets; every one with a CMakeLists.txt is added.
cfik_add_subdirectories()
