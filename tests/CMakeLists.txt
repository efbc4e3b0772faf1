# One CTest entry per test case (gtest_discover_tests); GUI tests run offscreen.
include(RidescopeTests)

# Debian's python3 (with numpy, SciPy, scikit-learn) for the tests that make or read
# reference files with independent producers; empty where there is none (they skip).
find_program(RIDESCOPE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RIDESCOPE_PYTHON3 python3)

add_subdirectory(engine)
add_subdirectory(importers)
if(RIDESCOPE_SANITIZE)  # the importers' fuzz harnesses and their regression inputs
  add_subdirectory(fuzz)
endif()
if(NOT RIDESCOPE_SANITIZE)  # the whole simulator in a Debug build with sanitizers is slow
  add_subdirectory(simulation)
  add_subdirectory(validation)
endif()
if(RIDESCOPE_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
if(RIDESCOPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
