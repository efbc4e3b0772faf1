# The CSV importer on a 1 h, 20-channel, 100 Hz ride log held in memory.
find_package(benchmark REQUIRED)
add_executable(bench_csv bench_csv.cpp)
target_link_libraries(bench_csv PRIVATE ridescope::importers benchmark::benchmark)
ridescope_warnings(bench_csv)
