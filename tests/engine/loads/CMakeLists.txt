# Load estimators of chapter 2: road slope, driveline, mass.
ridescope_gtest(test_engine_estimators SANITIZE SOURCES test_slope_mass.cpp LIBS ridescope::engine)
ridescope_gtest(test_engine_wheel_forces SANITIZE SOURCES test_wheel_forces.cpp LIBS ridescope::engine)

# Rainflow counting (section 2.3.5) and pseudo-damage (eq. 2.56).
ridescope_gtest(test_engine_rainflow SANITIZE SOURCES test_rainflow.cpp LIBS ridescope::engine)
