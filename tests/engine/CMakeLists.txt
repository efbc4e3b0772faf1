ridescope_gtest(test_engine SANITIZE
  SOURCES test_ride.cpp test_resample.cpp test_range_stats.cpp test_minmax_pyramid.cpp
          test_channel_catalog.cpp test_time_at_level.cpp
  LIBS ridescope::engine)
# The GPS speed match (speed_match.h) against records of a known offset.
ridescope_gtest(test_speed_match SANITIZE SOURCES test_speed_match.cpp LIBS ridescope::engine)
# The statistics of a fleet (section 5.3) and its personas (section 5.6) against numpy and
# scikit-learn (tests/data/fleet) and against closed-form populations.
ridescope_gtest(test_engine_fleet SANITIZE SOURCES fleet/test_fleet_statistics.cpp fleet/test_personas.cpp
  LIBS ridescope::engine)
# The reference tables of tests/data are what their scripts write (runs Debian's python3
# with numpy and scikit-learn; nothing of it is the engine's memory, so not again under the
# sanitizers).
if(NOT RIDESCOPE_SANITIZE)
    ridescope_gtest(test_engine_reference_scripts SOURCES test_reference_scripts.cpp)
  target_compile_definitions(test_engine_reference_scripts PRIVATE
    RIDESCOPE_PYTHON3="$<$<BOOL:${RIDESCOPE_PYTHON3}>:${RIDESCOPE_PYTHON3}>")
endif()
add_subdirectory(road)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(loads)
add_subdirectory(impact)
