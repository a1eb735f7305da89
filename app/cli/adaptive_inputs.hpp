#pragma once
// The adaptive direct model's command-line options (fuse and sweep).

#include "app/cli/arguments.hpp"
#include "core/filters/adaptive_direct_filter.hpp"

#include <optional>
#include <vector>

namespace vgyro::cli {

std::vector<OptionSpec> adaptiveOptionSpecs();

// The options when --adaptive is given, none otherwise. Throws std::invalid_argument naming
// the option for a bad value, or for a parameter given without --adaptive.
std::optional<AdaptiveOptions> adaptiveOptions(const Arguments& args);

} // namespace vgyro::cli
