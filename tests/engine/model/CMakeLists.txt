ridescope_gtest(test_engine_model SANITIZE
  SOURCES test_linear_inplane.cpp test_linear_ride.cpp
  LIBS ridescope::engine)
