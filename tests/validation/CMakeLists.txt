# Validation of the load estimators against simulated rides with ground truth
# (Figures 2.9–2.11 of the thesis).
ridescope_gtest(test_validation_loads SOURCES test_loads_validation.cpp LIBS ridescope::importers)
ridescope_gtest(test_validation_wheel_forces SOURCES test_wheel_forces_validation.cpp LIBS ridescope::importers)
ridescope_gtest(test_validation_road SOURCES test_road_validation.cpp LIBS ridescope::importers)
ridescope_gtest(test_validation_road_profile SOURCES test_road_profile_validation.cpp LIBS ridescope::importers)
# The impact detection on the simulated obstacles of Table 4.2 (Tables 4.4, 4.5) and the
# bundled model it trains.
ridescope_gtest(test_validation_impacts SOURCES test_impact_validation.cpp LIBS ridescope::importers)
