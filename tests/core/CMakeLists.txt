# filled per area
vgyro_add_test(sim_test.cpp vgyro::sim)
vgyro_add_test(io_test.cpp vgyro::io)
vgyro_add_test(statistics_test.cpp vgyro::analysis)
