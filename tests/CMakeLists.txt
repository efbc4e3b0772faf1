# One CTest entry per test case (gtest_discover_tests); GUI tests run offscreen.
include(RidescopeTests)

add_subdirectory(engine)
add_subdirectory(importers)
if(RIDESCOPE_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
if(RIDESCOPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
