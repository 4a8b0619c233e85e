# Tests of the fixed-capacity scene (firmware/include/cfik/scene.hpp).
cfik_add_gtest(cfik_scene_test SOURCES scene_test.cpp LIBS cfik_firmware LABELS unit)
