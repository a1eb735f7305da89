#pragma once
// What CSV and MAT files share about a recording's columns: the column names vgyro
// writes, the channel names read back from them, and the sample rate and timing checks
// of a time column.

#include "model/recording.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro::io {

// "time_s", "<channel>_dps" per gyro, then "reference_dps" when there is a reference.
// Throws std::invalid_argument for a channel name that would read back as the time or
// reference column.
std::vector<std::string> recordingColumnNames(const Recording& recording);

// The channel name of a gyro column: its name without the "_dps" unit, or "gyro<i+1>"
// when the column has no name.
std::string channelNameFromColumn(const std::string& columnName, std::size_t gyroIndex);

struct TimingFindings {
    double fsHz = 0.0;
    bool fsEstimated = false;          // fs came from the median time step
    std::size_t gaps = 0;              // steps > 1.5 T
    std::size_t nonMonotonicSteps = 0; // steps <= 0
    double maxJitterS = 0.0;           // max |dt - T| over the other steps
};

// The reason the time stamps cannot give a sample rate; readers prefix the file name.
class TimingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The sample rate (givenFsHz, else 1 / median step) and the time stamps' irregularities.
// Throws TimingError for fewer than 2 stamps without givenFsHz, a median step <= 0, or a
// givenFsHz more than 1 % away from the median step's rate.
TimingFindings analyseTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz);

} // namespace vgyro::io
