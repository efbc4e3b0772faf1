ridescope_gtest(test_sim_route SANITIZE SOURCES test_route.cpp test_road_surface.cpp test_rider.cpp LIBS ridescope::engine)
ridescope_gtest(test_sim_motorcycle SANITIZE SOURCES test_motorcycle.cpp LIBS ridescope::engine)
