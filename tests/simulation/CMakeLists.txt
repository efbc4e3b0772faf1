# The virtual test rider end to end: scenario files in, the three files out, the truth.
ridescope_gtest(test_simulation SOURCES test_simulation.cpp test_sample_ride.cpp LIBS ridescope::importers)
