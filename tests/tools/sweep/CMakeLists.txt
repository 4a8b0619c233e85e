if(NOT TARGET cfik_cell)
  return()
endif()
cfik_add_gtest(sweep_test_draws SOURCES draws_test.cpp LIBS cfik_cell cfik_sweep_draws LABELS unit)
