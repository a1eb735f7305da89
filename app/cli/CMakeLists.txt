add_executable(vgyro-cli main.cpp arguments.cpp cli_inputs.cpp adaptive_inputs.cpp simulate_command.cpp
                         report_command.cpp bode_command.cpp allan_command.cpp
                         convert_command.cpp simulation_inputs.cpp stream_command.cpp
                         tune_command.cpp serial_device.cpp record_command.cpp)
target_link_libraries(vgyro-cli PRIVATE vgyro::core vgyro_build_options)
vgyro_reuse_core_pch(vgyro-cli)
set_property(SOURCE main.cpp APPEND PROPERTY COMPILE_DEFINITIONS VGYRO_VERSION="${PROJECT_VERSION}")
vgyro_unity_build(vgyro-cli)
install(TARGETS vgyro-cli RUNTIME DESTINATION bin)
