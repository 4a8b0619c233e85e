# Tests of the bench programs, one sub-folder per concern; each owns its targets.
cfik_add_subdirectories()
