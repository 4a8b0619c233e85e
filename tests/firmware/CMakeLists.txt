# Tests of the real-time core, one sub-folder per firmware unit; each owns its targets.
cfik_add_subdirectories()
