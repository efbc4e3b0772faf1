ridescope_gtest(test_engine_road SANITIZE
  SOURCES test_road_class.cpp test_profile_generator.cpp test_road_psd.cpp test_iri.cpp
  LIBS ridescope::engine)
