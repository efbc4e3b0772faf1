ridescope_gtest(test_engine_road SANITIZE
  SOURCES test_road_class.cpp test_profile_generator.cpp test_road_psd.cpp test_iri.cpp
  test_curve_estimator.cpp test_hilliness.cpp test_roughness_estimator.cpp test_roughness_leakage.cpp test_circle_fit.cpp
  LIBS ridescope::engine)
