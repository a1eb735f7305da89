#pragma once
// A gyro array in data-sheet units for the tests, with docs/model.md's unit conversions
// written out here rather than taken from model/units.hpp (the tests stay independent).

#include "core/model/gyro_array.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace vgyro::test {

inline double sigmaOmegaDpsPerSqrtS(double qOmega) {
    return qOmega / 3600.0;
}
inline double arwToDpsPerSqrtHz(double arwDegPerSqrtHour) {
    return arwDegPerSqrtHour / 60.0;
}
inline double rrwToDpsPerSqrtS(double rrwDegPerHourPerSqrtHour) {
    return rrwDegPerHourPerSqrtHour / 216000.0;
}

// N gyros with an optional equal ARW correlation rho.
struct ArraySpec {
    std::vector<double> arwDegPerSqrtHour;
    std::vector<double> rrwDegPerHourPerSqrtHour;
    double rho = 0.0;
    double fsHz = 100.0;

    int gyroCount() const { return static_cast<int>(arwDegPerSqrtHour.size()); }
    Eigen::Index size() const { return static_cast<Eigen::Index>(arwDegPerSqrtHour.size()); }
    double periodS() const { return 1.0 / fsHz; }

    Eigen::MatrixXd correlation() const {
        const Eigen::Index n = size();
        return (1.0 - rho) * Eigen::MatrixXd::Identity(n, n) + rho * Eigen::MatrixXd::Ones(n, n);
    }

    GyroArrayModel model() const {
        std::vector<GyroNoise> gyros;
        for (std::size_t i = 0; i < arwDegPerSqrtHour.size(); ++i) {
            gyros.push_back({arwToDpsPerSqrtHz(arwDegPerSqrtHour[i]),
                             rrwToDpsPerSqrtS(rrwDegPerHourPerSqrtHour[i])});
        }
        if (rho == 0.0) {
            return GyroArrayModel(gyros, fsHz);
        }
        return GyroArrayModel(gyros, fsHz, correlation());
    }

    // sigma_n per gyro [(deg/s)/sqrt(Hz)] and sigma_b per gyro [(deg/s)/sqrt(s)].
    Eigen::VectorXd arwDps() const { return converted(arwDegPerSqrtHour, arwToDpsPerSqrtHz); }
    Eigen::VectorXd rrwDps() const { return converted(rrwDegPerHourPerSqrtHour, rrwToDpsPerSqrtS); }

    // R_d = diag(sigma_n) C diag(sigma_n) * fs, the per-sample white-noise covariance.
    Eigen::MatrixXd noiseCovariancePerSample() const {
        return arwDps().asDiagonal() * correlation() * arwDps().asDiagonal() * fsHz;
    }

    // sigma_bi^2 T per sample.
    Eigen::VectorXd biasIncrementVariance() const { return rrwDps().array().square() * periodS(); }

private:
    static Eigen::VectorXd converted(const std::vector<double>& values, double (*convert)(double)) {
        Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) {
            out(static_cast<Eigen::Index>(i)) = convert(values[i]);
        }
        return out;
    }
};

} // namespace vgyro::test
