# libFuzzer targets (the asan preset: clang with -fsanitize=fuzzer-no-link,address,undefined
# on everything, -fsanitize=fuzzer on these programs). scripts/fuzz builds and runs them
# from their seed corpora in fuzz/corpus/<target>/.
set(VGYRO_FUZZERS csv_reader mat_reader frame_parser frame_format)
foreach(name IN LISTS VGYRO_FUZZERS)
  add_executable(vgyro_fuzz_${name} ${name}_fuzzer.cpp)
  target_link_options(vgyro_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(vgyro_fuzz_${name} PRIVATE vgyro_build_options)
  vgyro_reuse_core_pch(vgyro_fuzz_${name})
endforeach()
target_link_libraries(vgyro_fuzz_csv_reader PRIVATE vgyro::io)
target_link_libraries(vgyro_fuzz_mat_reader PRIVATE vgyro::io)
target_link_libraries(vgyro_fuzz_frame_parser PRIVATE vgyro::stream)
target_link_libraries(vgyro_fuzz_frame_format PRIVATE vgyro::stream)

# The session JSON reader of ui/session with Qt Core alone (not the widgets of the ui
# library): its headers hold plain values, and these are the sources it needs. The frame
# format field's QSerialPort enums need that module's headers only, not its library.
find_package(Qt6 REQUIRED COMPONENTS Core SerialPort)
add_executable(vgyro_fuzz_session_json session_json_fuzzer.cpp
               "${PROJECT_SOURCE_DIR}/ui/session/session.cpp"
               "${PROJECT_SOURCE_DIR}/ui/panels/reference_settings.cpp"
               "${PROJECT_SOURCE_DIR}/ui/source/mapping_json.cpp"
               "${PROJECT_SOURCE_DIR}/ui/source/column_mapping.cpp")
target_include_directories(vgyro_fuzz_session_json PRIVATE "${PROJECT_SOURCE_DIR}"
                           "$<TARGET_PROPERTY:Qt6::SerialPort,INTERFACE_INCLUDE_DIRECTORIES>")
target_link_options(vgyro_fuzz_session_json PRIVATE -fsanitize=fuzzer)
target_link_libraries(vgyro_fuzz_session_json PRIVATE vgyro_build_options Qt6::Core vgyro::io
                      vgyro::filters vgyro::stream vgyro::pipeline)
