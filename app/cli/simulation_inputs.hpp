#pragma once
// The simulated array a command's options describe (a paper preset, adjusted or replaced by
// custom options): shared by `simulate` (to a CSV file) and `stream` (as live frames).

#include "app/cli/arguments.hpp"
#include "core/sim/array_simulator.hpp"

#include <string>
#include <vector>

namespace vgyro::cli {

// PRESET's companions: --seed, --duration, --fs, --gyros, --input and the array's noise
// options. durationHelp describes --duration's default for the command.
std::vector<OptionSpec> simulationOptionSpecs(const std::string& durationHelp);

// "Presets:" and one line per preset with its description, for --help.
std::string presetHelp();

// The files the simulation reads (a --input profile:FILE), which no output may replace.
std::vector<std::string> simulationInputFiles(const Arguments& args);

// The simulation of the arguments: the positional preset (at most one) with the options
// applied, or a custom array (--input required). Errors start with the command's name.
SimulationSpec simulationSpec(const Arguments& args, const std::string& command);

} // namespace vgyro::cli
