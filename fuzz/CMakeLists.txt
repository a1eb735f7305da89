# libFuzzer targets (the fuzz preset: clang with -fsanitize=fuzzer-no-link,address,undefined
# on everything, -fsanitize=fuzzer on these programs). scripts/fuzz builds and runs them
# from their seed corpora in fuzz/corpus/<target>/.
set(VGYRO_FUZZERS csv_reader mat_reader frame_parser frame_format)
foreach(name IN LISTS VGYRO_FUZZERS)
  add_executable(vgyro_fuzz_${name} ${name}_fuzzer.cpp)
  target_link_options(vgyro_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(vgyro_fuzz_${name} PRIVATE vgyro_build_options)
endforeach()
target_link_libraries(vgyro_fuzz_csv_reader PRIVATE vgyro::io)
target_link_libraries(vgyro_fuzz_mat_reader PRIVATE vgyro::io)
target_link_libraries(vgyro_fuzz_frame_parser PRIVATE vgyro::stream)
target_link_libraries(vgyro_fuzz_frame_format PRIVATE vgyro::stream)
