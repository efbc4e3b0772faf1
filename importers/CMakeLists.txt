# Importers turn files into the engine's ride model. Pure functions: a config in, a result
# out, warnings as data, progress and cancel through a callback. They may use Qt Core.
add_library(ridescope_importers
  import_error.cpp
  csv_importer.cpp
  mdf4_blocks.cpp
  mdf4_data.cpp
  mdf4_decode.cpp
  mdf4_group.cpp
  mdf4_reader.cpp
  ride_loader.cpp
  atomic_file.cpp
  profile_json.cpp
  series_csv.cpp
  vehicle_file.cpp
  tuning_file.cpp
  validation_scenarios.cpp
  scenario_file.cpp
  scenario_writer.cpp
  csv_table_writer.cpp
  gpx_writer.cpp
  gps_reader.cpp
  gpx_reader.cpp
  nmea_reader.cpp
  gps_alignment.cpp
  simulation_files.cpp
  resources.cpp
  labels_file.cpp
  label_training.cpp
  impact_model_file.cpp
  json_object.cpp
  channel_map.cpp
  feature_table.cpp
  bundled_impact_model.cpp
  dbc_file.cpp
  can_text_logs.cpp
  blf_log.cpp
  can_decoder.cpp
  can_ride_loader.cpp
  channel_table.cpp
  rpc3_file.cpp
  opencrg_file.cpp
  mat_writer.cpp
  file_hash.cpp
  fleet_profile.cpp
  json_tree.cpp
  fleet_store.cpp
  fleet_store_groups.cpp
  fleet_summary.cpp
  workspace_file.cpp
)
add_library(ridescope::importers ALIAS ridescope_importers)
target_include_directories(ridescope_importers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ridescope_importers PUBLIC ridescope::engine Qt6::Core)
# The fleet store (fleet_store.cpp): SQLite and PostgreSQL through Qt SQL's drivers, and
# SQLite's own API on the connection Qt's driver opened for the statements of many rows
# (the library the driver itself uses).
find_package(SQLite3 REQUIRED)
target_link_libraries(ridescope_importers PRIVATE Qt6::Sql SQLite::SQLite3)
# GeographicLib 2.1 ships a find module, no imported target.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
target_include_directories(ridescope_importers SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(ridescope_importers PRIVATE ${GeographicLib_LIBRARIES})
# MATLAB files (mat_writer.cpp): libmatio has no CMake config, only pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
target_link_libraries(ridescope_importers PRIVATE PkgConfig::MATIO)
# zlib, which Qt itself is built on: BLF containers (blf_log.cpp) and deflated MDF 4 data
# (mdf4_data.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(ridescope_importers PRIVATE ZLIB::ZLIB)
ridescope_warnings(ridescope_importers)
ridescope_sanitize(ridescope_importers)
ridescope_fuzz_instrument(ridescope_importers)
ridescope_qt_definitions(ridescope_importers)
# Where vehicle presets are found when the application is not installed (vehicle_file.cpp).
target_compile_definitions(ridescope_importers PRIVATE RIDESCOPE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
