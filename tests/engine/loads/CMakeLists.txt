# Rainflow counting (section 2.3.5) and pseudo-damage (eq. 2.56).
ridescope_gtest(test_engine_rainflow SANITIZE SOURCES test_rainflow.cpp LIBS ridescope::engine)
