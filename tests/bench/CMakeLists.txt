# The CSV importer on a 1 h, 20-channel, 100 Hz ride log held in memory.
find_package(benchmark REQUIRED)
add_executable(bench_csv bench_csv.cpp)
target_link_libraries(bench_csv PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_csv)

# The MDF 4 importer on a 1 h and a 4 h, 20-channel, 100 Hz ride of FLOAT64 held in memory.
add_executable(bench_mdf4 bench_mdf4.cpp)
target_link_libraries(bench_mdf4 PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_mdf4)

# The CAN-log importers: 1 M frames from BLF, ASC and candump logs decoded through a DBC.
find_package(ZLIB REQUIRED)
add_executable(bench_can bench_can.cpp)
target_link_libraries(bench_can PRIVATE ridescope::importers benchmark::benchmark ZLIB::ZLIB)
ridescope_warnings(bench_can)

# Replot of the review window's plots: 3.6 M samples (10 h at 100 Hz) into 1600 × 400.
if(RIDESCOPE_BUILD_GUI)
  find_package(benchmark REQUIRED)
  add_executable(bench_plot bench_plot.cpp gui_bench_main.cpp)
  target_link_libraries(bench_plot PRIVATE ridescope::widgets benchmark::benchmark)
  ridescope_warnings(bench_plot)
  ridescope_qt_definitions(bench_plot)

  # The load views on a 1 h ride: rainflow matrices drawn and recounted, slope and mass views.
  add_executable(bench_load_views bench_load_views.cpp gui_bench_main.cpp)
  target_link_libraries(bench_load_views PRIVATE ridescope::widgets benchmark::benchmark)
  ridescope_warnings(bench_load_views)
  ridescope_qt_definitions(bench_load_views)
endif()

# The road-surface engine: 1 km class profile at 1 cm, octave PSD and class of a 1 s
# window, IRI of 1 km.
find_package(benchmark REQUIRED)
add_executable(bench_road bench_road.cpp)
target_link_libraries(bench_road PRIVATE benchmark::benchmark ridescope::engine)
ridescope_warnings(bench_road)

# The ride simulator: one hour of riding.
add_executable(bench_simulate bench_simulate.cpp)
target_link_libraries(bench_simulate PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_simulate)

# The load estimators of chapter 2 (slope, driveline, mass), per sample.
add_executable(bench_estimators bench_estimators.cpp)
target_link_libraries(bench_estimators PRIVATE ridescope::engine benchmark::benchmark)
ridescope_warnings(bench_estimators)

# The wheel force chain (preprocessor and eq. 2.38–2.55), per sample.
add_executable(bench_wheel_forces bench_wheel_forces.cpp)
target_link_libraries(bench_wheel_forces PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_wheel_forces)

# One step of the simulator's motorcycle.
add_executable(bench_motorcycle bench_motorcycle.cpp)
target_link_libraries(bench_motorcycle PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_motorcycle)

# Rainflow counting into a 100-bin from-to matrix, one sample at a time and as a batch.
add_executable(bench_rainflow bench_rainflow.cpp)
target_link_libraries(bench_rainflow PRIVATE ridescope::engine benchmark::benchmark)
ridescope_warnings(bench_rainflow)

# The whole analysis of the bundled sample ride (resampling, load chain, road estimators).
add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_analysis)

# The impact classifiers of Table 4.4: one predict() of each.
add_executable(bench_impact bench_impact.cpp)
target_link_libraries(bench_impact PRIVATE ridescope::engine benchmark::benchmark)
ridescope_warnings(bench_impact)

# The online impact detector with the bundled model on simulated rides, per sample and per window.
add_executable(bench_impact_detector bench_impact_detector.cpp)
target_link_libraries(bench_impact_detector PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_impact_detector)

# The time-history formats on a 1 h, 20-channel, 100 Hz table: RPC III read and written in
# memory (SHORT_INTEGER and FLOATING_POINT), a MATLAB file written.
add_executable(bench_time_history bench_time_history.cpp)
target_link_libraries(bench_time_history PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_time_history)

# The fleet store: 10 000 profiles ingested into SQLite and summarised.
add_executable(bench_fleet bench_fleet.cpp)
target_link_libraries(bench_fleet PRIVATE ridescope::importers benchmark::benchmark Qt6::Core)
ridescope_warnings(bench_fleet)

# Ride logs analysed in parallel for ridescope fleet, on 1 and on 2 workers; and the whole
# command on 10 000 profile.json files.
if(RIDESCOPE_BUILD_GUI)
  add_executable(bench_fleet_rides bench_fleet_rides.cpp)
  target_link_libraries(bench_fleet_rides PRIVATE ridescope::app benchmark::benchmark)
  ridescope_warnings(bench_fleet_rides)
  add_dependencies(bench_fleet_rides ridescope)
  target_compile_definitions(bench_fleet_rides PRIVATE RIDESCOPE_EXECUTABLE="$<TARGET_FILE:ridescope>")
endif()
