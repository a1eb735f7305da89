# One GoogleTest program per core area.
vgyro_add_test(sim_test.cpp vgyro::sim)
vgyro_add_test(io_test.cpp vgyro::io)
vgyro_add_test(statistics_test.cpp vgyro::analysis)
vgyro_add_test(filters_test.cpp vgyro::filters vgyro::sim)
vgyro_add_test(frequency_response_test.cpp vgyro::analysis vgyro::sim)
vgyro_add_test(mat_test.cpp vgyro::io PkgConfig::MATIO)
vgyro_add_test(allan_test.cpp vgyro::analysis vgyro::sim)
vgyro_add_test(stream_test.cpp vgyro::stream)
vgyro_add_test(mat_damage_test.cpp vgyro::io)
vgyro_add_test(text_hostile_test.cpp vgyro::io)
vgyro_add_test(fuzz_regression_test.cpp vgyro::io)
target_compile_definitions(vgyro_fuzz_regression_test
                           PRIVATE VGYRO_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/fuzz/corpus")
