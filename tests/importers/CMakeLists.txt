# The CSV ride-log importer and the ride file loader (channels.md, "CSV ride logs").
ridescope_gtest(test_csv_importer SANITIZE
  SOURCES test_csv_importer.cpp
  LIBS ridescope::importers)
ridescope_gtest(test_ride_loader SANITIZE
  SOURCES test_ride_loader.cpp
  LIBS ridescope::importers)
# MDF 4 files (docs/formats.md, "MDF4") against the files tests/data/mdf4/make_mdf4.py writes.
ridescope_gtest(test_mdf4_reader SANITIZE
  SOURCES test_mdf4_reader.cpp
  LIBS ridescope::importers)
# MDF 4 files of an independent producer, mf4-rs (tests/data/mdf4/make_mf4rs.mjs).
ridescope_gtest(test_mdf4_mf4rs SANITIZE SOURCES test_mdf4_mf4rs.cpp LIBS ridescope::importers)
# Writers (GPX, readable JSON) and the fleet's fast JSON reader against Qt's.
ridescope_gtest(test_writers SANITIZE
  SOURCES test_gpx_writer.cpp test_json_writer.cpp test_json_tree.cpp
  LIBS ridescope::importers)
# GPS tracks: GPX and NMEA against the files of gpxpy and pynmea2 (tests/data/gps).
ridescope_gtest(test_gps_reader SANITIZE SOURCES test_gps_reader.cpp LIBS ridescope::importers)
# Vehicle files (vehicle.md), scenario files and road profiles (scenario.md).
ridescope_gtest(test_sim_files SANITIZE
  SOURCES test_vehicle_file.cpp test_scenario_file.cpp
  LIBS ridescope::importers)
ridescope_gtest(test_scenario_writer SANITIZE SOURCES test_scenario_writer.cpp LIBS ridescope::importers)
# The estimators' tuning of a vehicle file (vehicle.md; docs/tuning.md is generated from it).
ridescope_gtest(test_tuning_file SANITIZE SOURCES test_tuning_file.cpp LIBS ridescope::importers)
# The labels file of the labelling tool; a child process that saves it in a loop is killed
# to prove the writes atomic.
add_executable(labels_autosave_child labels_autosave_child.cpp)
target_link_libraries(labels_autosave_child PRIVATE ridescope::importers)
ridescope_warnings(labels_autosave_child)
ridescope_sanitize(labels_autosave_child)
ridescope_gtest(test_labels_file SANITIZE SOURCES test_labels_file.cpp LIBS ridescope::importers)
add_dependencies(test_labels_file labels_autosave_child)
target_compile_definitions(test_labels_file PRIVATE RIDESCOPE_LABELS_CHILD="$<TARGET_FILE:labels_autosave_child>")
# The training set built from a label set (the labelled rides read from their files).
ridescope_gtest(test_label_training SANITIZE SOURCES test_label_training.cpp LIBS ridescope::importers)
# Impact model files and feature tables (the files of `ridescope train`, `cv`, `predict`).
ridescope_gtest(test_impact_files SANITIZE SOURCES test_impact_model_file.cpp test_feature_table.cpp
  LIBS ridescope::importers)
# CAN logs (candump, Vector ASC and BLF) decoded through DBC files, against files python-can,
# canmatrix and can-utils wrote (tests/data/can/make_can_logs.py).
ridescope_gtest(test_can_logs SANITIZE SOURCES test_dbc_file.cpp test_can_logs.cpp LIBS ridescope::importers)
# Time-history and road-surface formats (docs/formats.md): RPC III against the files
# tests/data/rpc/make_reference_rpc.py writes, OpenCRG against tests/data/crg, the MATLAB
# writer read back by libmatio and by SciPy (python3-scipy), and the channel table they share.
ridescope_gtest(test_time_history_files SANITIZE
  SOURCES test_rpc3_file.cpp test_opencrg_file.cpp test_mat_writer.cpp test_channel_table.cpp
  LIBS ridescope::importers PkgConfig::MATIO)
target_compile_definitions(test_time_history_files PRIVATE
  RIDESCOPE_PYTHON3="$<$<BOOL:${RIDESCOPE_PYTHON3}>:${RIDESCOPE_PYTHON3}>")
# Channel maps: a logger's channels renamed and converted onto the canonical ones, per logger.
ridescope_gtest(test_channel_map SANITIZE SOURCES test_channel_map.cpp LIBS ridescope::importers)
# Workspace files: the rides, plots and window of a session; a child process that saves one
# in a loop is killed to prove the writes atomic (tests/support/save_loop.h).
add_executable(workspace_save_child workspace_save_child.cpp)
target_link_libraries(workspace_save_child PRIVATE ridescope::importers)
ridescope_warnings(workspace_save_child)
ridescope_sanitize(workspace_save_child)
ridescope_gtest(test_workspace_file SANITIZE SOURCES test_workspace_file.cpp LIBS ridescope::importers)
add_dependencies(test_workspace_file workspace_save_child)
target_compile_definitions(test_workspace_file PRIVATE RIDESCOPE_WORKSPACE_CHILD="$<TARGET_FILE:workspace_save_child>")
# The fleet store on SQLite and on a private PostgreSQL server that the fixture starts and
# stops (tests/support/postgres_server.sh; not in the sanitizer build, which has no need of
# a second server).
if(NOT RIDESCOPE_SANITIZE)
  set(fleet_postgres_dir ${PROJECT_BINARY_DIR}/tests/importers/fleet-postgres)  # also tests/app
  add_test(NAME FleetPostgresServer.Start
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.sh start ${fleet_postgres_dir})
  add_test(NAME FleetPostgresServer.Stop
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.sh stop ${fleet_postgres_dir})
  set_tests_properties(FleetPostgresServer.Start PROPERTIES FIXTURES_SETUP fleet_postgres TIMEOUT 120)
  set_tests_properties(FleetPostgresServer.Stop PROPERTIES FIXTURES_CLEANUP fleet_postgres TIMEOUT 60)
  ridescope_gtest(test_fleet_store SOURCES test_fleet_store.cpp LIBS ridescope::importers Qt6::Sql
    PROPERTIES FIXTURES_REQUIRED fleet_postgres)
  target_compile_definitions(test_fleet_store PRIVATE RIDESCOPE_TEST_POSTGRES_DIR="${fleet_postgres_dir}")
endif()
