ridescope_gtest(test_engine_model SANITIZE
  SOURCES test_linear_inplane.cpp
  LIBS ridescope::engine)
