# The application end to end: the `ridescope` executable headless, and the main window.
ridescope_gtest(test_cli SOURCES test_cli.cpp test_cli_rainflow.cpp test_cli_road.cpp test_cli_validate.cpp
  test_cli_impact.cpp test_cli_analyze_impacts.cpp test_cli_gps.cpp test_cli_report.cpp
  test_cli_channel_map.cpp LIBS Qt6::Core)
add_dependencies(test_cli ridescope)
target_compile_definitions(test_cli PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>")
# convert, export and roadclass on OpenCRG (time-history and road-surface formats).
ridescope_gtest(test_cli_convert SOURCES test_cli_convert.cpp LIBS Qt6::Core)
add_dependencies(test_cli_convert ridescope)
target_compile_definitions(test_cli_convert PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>"
  RIDESCOPE_PYTHON3="$<$<BOOL:${RIDESCOPE_PYTHON3}>:${RIDESCOPE_PYTHON3}>")

ridescope_gtest(test_main_window GUI SOURCES test_main_window.cpp test_load_views_window.cpp test_translations.cpp
  test_figure_export_window.cpp test_channel_map_window.cpp
  LIBS ridescope::app Qt6::Test)
target_compile_definitions(test_main_window PRIVATE RIDESCOPE_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
qt_add_resources(test_main_window "test_translations" PREFIX "/i18n" BASE ${PROJECT_BINARY_DIR}/app
  FILES ${RIDESCOPE_QM_FILES})

# The hilliness and transfer function docks after estimating the simulated sample ride.
ridescope_gtest(test_road_docks_window GUI SOURCES test_road_docks_window.cpp LIBS ridescope::app Qt6::Test)

# The road PSD dock and the road-class strip after estimating the simulated sample ride.
ridescope_gtest(test_road_psd_window GUI SOURCES test_road_psd_window.cpp LIBS ridescope::app Qt6::Test)

# The labelling tool in the main window: candidates, keys, undo, markers, autosave, stale rides.
ridescope_gtest(test_labelling GUI SOURCES test_labelling.cpp LIBS ridescope::app Qt6::Test)
# The training dialog: cross-validation in the worker, Table 4.5, Figures 4.10 and 4.13.
ridescope_gtest(test_training_dialog GUI SOURCES test_training_dialog.cpp LIBS ridescope::app Qt6::Test)
# Ride → Attach GPS track…: the offset dialog's proposal and the ride that takes the track.
ridescope_gtest(test_gps_attach_window GUI SOURCES test_gps_attach_window.cpp LIBS ridescope::app Qt6::Test)
# Opening a CAN log in the review window with its DBC file.
ridescope_gtest(test_can_open_window GUI SOURCES test_can_open_window.cpp LIBS ridescope::app Qt6::Test)
# analyze and plot of CAN logs with --dbc.
ridescope_gtest(test_cli_can SOURCES test_cli_can.cpp LIBS Qt6::Core)
add_dependencies(test_cli_can ridescope)
target_compile_definitions(test_cli_can PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>")
# One ride as CSV, MDF 4 and CAN logs + DBC (tests/data/same_ride): the same profile.json.
ridescope_gtest(test_cli_same_ride_formats SOURCES test_cli_same_ride_formats.cpp LIBS Qt6::Core ridescope::importers)
add_dependencies(test_cli_same_ride_formats ridescope)
target_compile_definitions(test_cli_same_ride_formats PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>")
# Workspaces: saved and restored whole in a fresh window, changed rides reported, autosave,
# and Ride → Compare rides….
ridescope_gtest(test_workspace_window GUI SOURCES test_workspace_window.cpp LIBS ridescope::app Qt6::Test)
# Rides compared at offsets: the rainflow, curve map, road PSD and labels docks read each at its own time.
ridescope_gtest(test_compare_docks_window GUI SOURCES test_compare_docks_window.cpp LIBS ridescope::app Qt6::Test)
# Simulated rides in a workspace: simulated again bit for bit; a changed scenario reported.
ridescope_gtest(test_workspace_simulated_window GUI SOURCES test_workspace_simulated_window.cpp LIBS ridescope::app Qt6::Test)
# ridescope fleet on SQLite and on the fleet_postgres fixture's server (tests/importers).
ridescope_gtest(test_cli_fleet SOURCES test_cli_fleet.cpp LIBS Qt6::Core PROPERTIES FIXTURES_REQUIRED fleet_postgres)
add_dependencies(test_cli_fleet ridescope)
target_compile_definitions(test_cli_fleet PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>"
  RIDESCOPE_TEST_POSTGRES_DIR="${PROJECT_BINARY_DIR}/tests/importers/fleet-postgres")
# The fleet window on a fleet.json and its SQLite store.
ridescope_gtest(test_fleet_window GUI SOURCES test_fleet_window.cpp LIBS ridescope::app Qt6::Test)
# File → Open fleet database… on the fleet_postgres fixture's server and on a read-only SQLite file.
ridescope_gtest(test_fleet_window_stores GUI SOURCES test_fleet_window_stores.cpp LIBS ridescope::app Qt6::Sql Qt6::Test
  PROPERTIES FIXTURES_REQUIRED fleet_postgres)
target_compile_definitions(test_fleet_window_stores PRIVATE
  RIDESCOPE_TEST_POSTGRES_DIR="${PROJECT_BINARY_DIR}/tests/importers/fleet-postgres")
