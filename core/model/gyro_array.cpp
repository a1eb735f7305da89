#include "core/model/gyro_array.hpp"

#include "core/model/recording.hpp"
#include "core/model/units.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vgyro {

void validateCorrelationMatrix(const Eigen::MatrixXd& correlation, int gyroCount) {
    if (correlation.rows() != gyroCount || correlation.cols() != gyroCount) {
        std::ostringstream msg;
        msg << "ARW correlation matrix is " << correlation.rows() << " x " << correlation.cols()
            << ", expected " << gyroCount << " x " << gyroCount;
        throw std::invalid_argument(msg.str());
    }
    for (int i = 0; i < gyroCount; ++i) {
        if (std::abs(correlation(i, i) - 1.0) > 1e-12) {
            std::ostringstream msg;
            msg << "ARW correlation matrix: diagonal element (" << i + 1 << "," << i + 1 << ") is "
                << correlation(i, i) << ", expected 1";
            throw std::invalid_argument(msg.str());
        }
        for (int j = 0; j < gyroCount; ++j) {
            const double rho = correlation(i, j);
            if (!std::isfinite(rho) || std::abs(rho - correlation(j, i)) > 1e-12) {
                std::ostringstream msg;
                msg << "ARW correlation matrix is not symmetric at (" << i + 1 << "," << j + 1
                    << ")";
                throw std::invalid_argument(msg.str());
            }
        }
    }
    Eigen::LLT<Eigen::MatrixXd> llt(correlation);
    if (llt.info() != Eigen::Success) {
        throw std::invalid_argument(
            "ARW correlation matrix is not positive definite (for N gyros with equal "
            "correlation rho, rho must lie in (-1/(N-1), 1))");
    }
}

GyroArrayModel::GyroArrayModel(std::vector<GyroNoise> gyros, double fsHz,
                               std::optional<Eigen::MatrixXd> arwCorrelation)
    : gyros_(std::move(gyros))
    , fsHz_(fsHz)
    , correlation_(std::move(arwCorrelation)) {
    if (gyros_.size() < 2) {
        throw std::invalid_argument("a gyro array needs at least 2 gyros, got " +
                                    std::to_string(gyros_.size()));
    }
    if (const auto problem = gyroCountProblem(gyros_.size())) { // the upper limit
        throw std::invalid_argument(*problem);
    }
    if (!(fsHz_ > 0.0) || !std::isfinite(fsHz_)) {
        throw std::invalid_argument("sample rate fs must be > 0 Hz");
    }
    for (std::size_t i = 0; i < gyros_.size(); ++i) {
        const GyroNoise& g = gyros_[i];
        if (!(g.arwDpsPerSqrtHz > 0.0) || !std::isfinite(g.arwDpsPerSqrtHz)) {
            throw std::invalid_argument("gyro " + std::to_string(i + 1) +
                                        ": ARW must be > 0 (the filters need measurement noise)");
        }
        if (!(g.rrwDpsPerSqrtS >= 0.0) || !std::isfinite(g.rrwDpsPerSqrtS)) {
            throw std::invalid_argument("gyro " + std::to_string(i + 1) + ": RRW must be >= 0");
        }
    }
    if (correlation_) {
        validateCorrelationMatrix(*correlation_, gyroCount());
    }
}

GyroArrayModel GyroArrayModel::identical(int gyroCount, double fsHz, double arwDegPerSqrtHour,
                                         double rrwDegPerHourPerSqrtHour) {
    if (gyroCount < 2) {
        throw std::invalid_argument("a gyro array needs at least 2 gyros, got " +
                                    std::to_string(gyroCount));
    }
    const GyroNoise noise{units::arwToDpsPerSqrtHz(arwDegPerSqrtHour),
                          units::rrwToDpsPerSqrtS(rrwDegPerHourPerSqrtHour)};
    return GyroArrayModel(std::vector<GyroNoise>(static_cast<std::size_t>(gyroCount), noise), fsHz);
}

Eigen::MatrixXd GyroArrayModel::arwCorrelation() const {
    return correlation_ ? *correlation_ : Eigen::MatrixXd::Identity(gyroCount(), gyroCount());
}

Eigen::MatrixXd GyroArrayModel::measurementPsd() const {
    Eigen::VectorXd sigma(gyroCount());
    for (int i = 0; i < gyroCount(); ++i) {
        sigma(i) = gyro(i).arwDpsPerSqrtHz;
    }
    return sigma.asDiagonal() * arwCorrelation() * sigma.asDiagonal();
}

Eigen::MatrixXd GyroArrayModel::measurementCovariancePerSample() const {
    return measurementPsd() * fsHz_;
}

Eigen::VectorXd GyroArrayModel::biasPsd() const {
    Eigen::VectorXd psd(gyroCount());
    for (int i = 0; i < gyroCount(); ++i) {
        psd(i) = gyro(i).rrwDpsPerSqrtS * gyro(i).rrwDpsPerSqrtS;
    }
    return psd;
}

} // namespace vgyro
