#pragma once
// Description of a gyro array: N gyros, their noise densities and the sample rate.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace vgyro {

// Noise of one gyro in internal units.
struct GyroNoise {
    double arwDpsPerSqrtHz = 0.0; // white rate noise density sigma_n, (deg/s)/sqrt(Hz)
    double rrwDpsPerSqrtS = 0.0;  // bias random-walk density sigma_b, (deg/s)/sqrt(s)
};

// N >= 2 gyros sampled at fsHz; optional correlation matrix of the ARW noises.
class GyroArrayModel {
public:
    // Throws std::invalid_argument with a readable reason when the description is invalid
    // (N < 2, fs <= 0, negative or non-finite densities, zero ARW, correlation not
    // symmetric / not unit-diagonal / not positive definite).
    GyroArrayModel(std::vector<GyroNoise> gyros, double fsHz,
                   std::optional<Eigen::MatrixXd> arwCorrelation = std::nullopt);

    // N identical gyros, parameters in data-sheet units.
    static GyroArrayModel identical(int gyroCount, double fsHz, double arwDegPerSqrtHour,
                                    double rrwDegPerHourPerSqrtHour);

    int gyroCount() const { return static_cast<int>(gyros_.size()); }
    double fsHz() const { return fsHz_; }
    double samplePeriodS() const { return 1.0 / fsHz_; }
    const std::vector<GyroNoise>& gyros() const { return gyros_; }
    const GyroNoise& gyro(int i) const { return gyros_[static_cast<std::size_t>(i)]; }
    bool hasCorrelation() const { return correlation_.has_value(); }
    // Correlation matrix of the ARW noises (identity when none was given).
    Eigen::MatrixXd arwCorrelation() const;

    // Continuous measurement noise PSD R1 [(deg/s)^2/Hz], N x N.
    Eigen::MatrixXd measurementPsd() const;
    // Per-sample measurement noise covariance R_d = R1 * fs [(deg/s)^2], N x N.
    Eigen::MatrixXd measurementCovariancePerSample() const;
    // Bias random-walk PSDs sigma_bi^2 [(deg/s)^2/s], length N.
    Eigen::VectorXd biasPsd() const;

private:
    std::vector<GyroNoise> gyros_;
    double fsHz_;
    std::optional<Eigen::MatrixXd> correlation_;
};

// Validates a correlation matrix; throws std::invalid_argument explaining what is wrong.
void validateCorrelationMatrix(const Eigen::MatrixXd& correlation, int gyroCount);

} // namespace vgyro
