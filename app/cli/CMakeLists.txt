add_executable(vgyro-cli main.cpp arguments.cpp cli_inputs.cpp simulate_command.cpp
                         report_command.cpp bode_command.cpp allan_command.cpp
                         convert_command.cpp simulation_inputs.cpp stream_command.cpp
                         tune_command.cpp)
target_link_libraries(vgyro-cli PRIVATE vgyro::core vgyro_build_options)
install(TARGETS vgyro-cli RUNTIME DESTINATION bin)
