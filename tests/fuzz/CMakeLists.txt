# Fuzzing. The targets (targets/) are plain functions: the libFuzzer binaries
# (libfuzzer/, clang only) are built and run by scripts/fuzz in their own
# configuration, here as the CTest tests labelled `fuzz` (about 60 s each);
# the regression test replays their seeds and every kept crash input
# (corpus/<target>/) in the normal build.
nbvscout_test(fuzz_regression_tests
  SOURCES fuzz_regression_test.cpp targets/frame_decoder_target.cpp targets/telegram_framer_target.cpp
  DEPS nbvscout_link nbvscout_sick
  LABELS unit link)

set(NBVSCOUT_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under CTest")
add_test(NAME fuzz_build COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz build)
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_binaries TIMEOUT 1200
                     RESOURCE_LOCK realtime)
foreach(name frame_decoder telegram_framer)
  add_test(NAME fuzz_${name} COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz run ${name} ${NBVSCOUT_FUZZ_SECONDS})
  # One at a time, and never beside a timing test: the machine has two cores.
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_binaries
                       RESOURCE_LOCK realtime TIMEOUT 600)
endforeach()
