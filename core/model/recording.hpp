#pragma once
// A recording of a gyro array: N rate channels at a fixed sample rate, time stamps and
// an optional reference (true) rate. Rates are stored sample-major (an N x K column-major
// matrix, one column per sample) so the filters read memory linearly.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {

struct Recording {
    double fsHz = 0.0;
    Eigen::VectorXd timeS;                      // K time stamps [s]
    Eigen::MatrixXd ratesDps;                   // N x K gyro rates [deg/s]
    std::optional<Eigen::VectorXd> referenceDps; // K reference rates [deg/s]
    std::vector<std::string> channelNames;      // N names, e.g. "gyro1"
    std::string provenance;                     // how the data came to be (file, command)

    int gyroCount() const { return static_cast<int>(ratesDps.rows()); }
    Eigen::Index sampleCount() const { return ratesDps.cols(); }
    double durationS() const { return static_cast<double>(sampleCount()) / fsHz; }

    // Throws std::invalid_argument when sizes disagree, N < 2, fs <= 0 or a value is
    // not finite.
    void validate() const;
    // Evenly spaced time stamps t_k = k / fs.
    static Eigen::VectorXd uniformTimeS(Eigen::Index sampleCount, double fsHz);
    static std::vector<std::string> defaultChannelNames(int gyroCount);
};

} // namespace vgyro
