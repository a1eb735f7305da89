#pragma once
// A recording of a gyro array: N rate channels at a fixed sample rate, time stamps and
// an optional reference (true) rate. Rates are stored sample-major (an N x K column-major
// matrix, one column per sample) so the filters read memory linearly.

#include "core/model/time_axis.hpp"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// The most gyro channels any recording, stream or command takes: beyond it the filters'
// N x N solves (the direct filter's bandwidth, the Allan fits) take minutes.
inline constexpr int kMaxGyroChannels = 256;
// The largest magnitude of a rate, reference or time stamp: the statistics square and sum
// the values over up to 10^10 samples, which must not overflow a double (1e308).
inline constexpr double kMaxValueMagnitude = 1e100;

// nullopt, or why a recording cannot have gyroCount channels (under 2 or over
// kMaxGyroChannels): the one place the limit is checked.
std::optional<std::string> gyroCountProblem(std::size_t gyroCount);

struct Recording {
    double fsHz = 0.0;
    TimeAxis timeS;                              // K time stamps [s]
    Eigen::MatrixXd ratesDps;                    // N x K gyro rates [deg/s]
    std::optional<Eigen::VectorXd> referenceDps; // K reference rates [deg/s]
    std::vector<std::string> channelNames;       // N names, e.g. "gyro1"
    std::string provenance;                      // how the data came to be (file, command)

    int gyroCount() const { return static_cast<int>(ratesDps.rows()); }
    Eigen::Index sampleCount() const { return ratesDps.cols(); }
    double durationS() const { return static_cast<double>(sampleCount()) / fsHz; }
    // The channel's name, or "gyro <channel + 1>" when the recording has no names.
    std::string channelLabel(int channel) const;

    // Throws std::invalid_argument when sizes disagree, gyroCountProblem(N), fs <= 0 or a
    // value is not finite or over kMaxValueMagnitude.
    void validate() const;
    // Evenly spaced time stamps t_k = k / fs.
    static TimeAxis uniformTimeS(Eigen::Index sampleCount, double fsHz);
    static std::vector<std::string> defaultChannelNames(int gyroCount);
};

} // namespace vgyro
