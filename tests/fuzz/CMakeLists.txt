# Fuzz harnesses of the importers (docs/formats.md, "Robustness"): one program a format,
# LLVMFuzzerTestOneInput over the importer's pure function from bytes. Built with libFuzzer
# when RIDESCOPE_FUZZ is on (clang and the sanitizer build), with a plain driver that runs
# given files otherwise.
#
# Tests:
#   fuzz_NAME.regression   runs the harness once over every seed (corpus/NAME) and every
#                          crash ever found (crashes/NAME): these must stay fixed.
#   fuzz_NAME.fuzz         (label "fuzz", RIDESCOPE_FUZZ only) fuzzes for
#                          RIDESCOPE_FUZZ_SECONDS; a crash fails it and leaves the input in
#                          the build folder's fuzz/NAME/artifacts, printed in the output.

set(RIDESCOPE_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz_NAME.fuzz test fuzzes")

# name, and the longest input worth trying (bytes): a few of the largest seeds.
set(ridescope_fuzzers
  csv 4096
  mdf4 8192
  dbc 4096
  can_log 4096
  gps 4096
  rpc3 20000
  opencrg 4096
  vehicle 4096
  scenario 4096
  labels 4096
  impact_model 4096
  channel_map 4096
  fleet_profile 4096)

find_program(RIDESCOPE_BASH bash REQUIRED)
add_custom_target(fuzzers)  # every harness: `cmake --build DIR --target fuzzers`

while(ridescope_fuzzers)
  list(POP_FRONT ridescope_fuzzers name max_len)
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  add_dependencies(fuzzers ${target})
  target_link_libraries(${target} PRIVATE ridescope::importers)
  ridescope_warnings(${target})
  ridescope_sanitize(${target})
  ridescope_qt_definitions(${target})
  if(RIDESCOPE_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE fuzz_driver.cpp)
  endif()

  file(GLOB inputs CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
    ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name}/*)
  add_test(NAME ${target}.regression COMMAND ${target} ${inputs})
  set_tests_properties(${target}.regression PROPERTIES TIMEOUT 120)

  if(RIDESCOPE_FUZZ)
    add_test(NAME ${target}.fuzz
      COMMAND ${RIDESCOPE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}> ${name}
              ${RIDESCOPE_FUZZ_SECONDS} ${max_len} ${CMAKE_CURRENT_BINARY_DIR}/${name} ${CMAKE_CURRENT_SOURCE_DIR})
    math(EXPR timeout "${RIDESCOPE_FUZZ_SECONDS} + 120")
    set_tests_properties(${target}.fuzz PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  endif()
endwhile()
