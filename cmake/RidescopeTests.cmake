# Test helpers. Engine and importer tests need no QApplication; GUI tests use the shared
# headless main in tests/support/gui_test_main.cpp.

set(RIDESCOPE_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")
set(RIDESCOPE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

# ridescope_gtest(NAME SOURCES... LIBS ... [SANITIZE])
function(ridescope_gtest name)
  cmake_parse_arguments(ARG "SANITIZE;GUI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock)
  if(ARG_GUI)
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/gui_test_main.cpp)
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    ridescope_qt_definitions(${name})
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
  target_compile_definitions(${name} PRIVATE
    RIDESCOPE_TEST_DATA_DIR="${RIDESCOPE_TEST_DATA_DIR}"
    RIDESCOPE_SHARED_DIR="${RIDESCOPE_SHARED_DIR}"
    RIDESCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RIDESCOPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  ridescope_warnings(${name})
  if(ARG_SANITIZE)
    ridescope_sanitize(${name})
  endif()
  set(props TIMEOUT 120)
  if(ARG_GUI)
    list(APPEND props ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()
