# Tests of the tools, one sub-folder per tool; each owns its targets.
cfik_add_subdirectories()
