# The CSV ride-log importer and the ride file loader (channels.md, "CSV ride logs").
ridescope_gtest(test_csv_importer SANITIZE
  SOURCES test_csv_importer.cpp
  LIBS ridescope::importers)
ridescope_gtest(test_ride_loader SANITIZE
  SOURCES test_ride_loader.cpp
  LIBS ridescope::importers)
ridescope_gtest(test_writers SANITIZE
  SOURCES test_gpx_writer.cpp
  LIBS ridescope::importers)
# Vehicle files (vehicle.md), scenario files and road profiles (scenario.md).
ridescope_gtest(test_sim_files SANITIZE
  SOURCES test_vehicle_file.cpp test_scenario_file.cpp
  LIBS ridescope::importers)
ridescope_gtest(test_scenario_writer SANITIZE SOURCES test_scenario_writer.cpp LIBS ridescope::importers)
# The estimators' tuning of a vehicle file (vehicle.md; docs/tuning.md is generated from it).
ridescope_gtest(test_tuning_file SANITIZE SOURCES test_tuning_file.cpp LIBS ridescope::importers)
