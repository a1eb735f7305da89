#pragma once
// Simulator presets for the paper's scenarios (Tables 2-5), a static and a mixed recording.

#include "core/sim/array_simulator.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vgyro {

struct Scenario {
    std::string name;
    std::string description;
    SimulationSpec spec;
    std::vector<double> paperQOmegaValues; // the q_omega rows of the paper's table (paper unit)
};

// "table2-constant", "table3-sine", "table4-turntable-constant", "table5-turntable-swing",
// "static", "mixed" (still, swinging, still, held rate: the adaptive model's test record).
std::vector<std::string> scenarioNames();

// Throws std::invalid_argument listing the valid names when name is unknown.
Scenario scenario(const std::string& name, std::uint64_t seed);

} // namespace vgyro
