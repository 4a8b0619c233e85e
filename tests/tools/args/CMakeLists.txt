if(NOT TARGET cfik_args)
  return()
endif()
cfik_add_gtest(args_test_parse_number SOURCES parse_number_test.cpp LIBS cfik_args LABELS unit)
