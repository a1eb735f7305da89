#pragma once
// What the array model panel holds, as plain values (sessions store them without a widget).

#include "core/filters/filter_options.hpp"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace vgyro::ui {

struct ArrayParameters {
    std::vector<double> arwDegPerSqrtHour;        // one per gyro
    std::vector<double> rrwDegPerHourPerSqrtHour; // one per gyro
    // Off-diagonal ARW correlation: none, one value for all pairs, or a full matrix.
    std::optional<double> equalCorrelation;
    std::optional<Eigen::MatrixXd> correlationMatrix;
    FilterOptions options;
};

} // namespace vgyro::ui
