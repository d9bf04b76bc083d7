# The libFuzzer binaries, built only in the clang configuration that
# scripts/fuzz sets up (NBVSCOUT_FUZZ=ON, sanitizers fuzzer-no-link,address,
# undefined on every library).
set(targets ${CMAKE_CURRENT_SOURCE_DIR}/../targets)
foreach(name frame_decoder telegram_framer)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${targets}/${name}_target.cpp)
  nbvscout_defaults(fuzz_${name})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE nbvscout_link nbvscout_sick)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_write_seeds write_seeds.cpp ${targets}/frame_decoder_target.cpp
                                ${targets}/telegram_framer_target.cpp)
nbvscout_defaults(fuzz_write_seeds)
target_include_directories(fuzz_write_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_write_seeds PRIVATE nbvscout_link nbvscout_sick)
