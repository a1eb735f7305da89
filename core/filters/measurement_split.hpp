#pragma once
// Splits the N gyro readings y into N-1 whitened differences, which do not see the common
// rate, and one common-mode reading, the best linear unbiased mean of the gyros, which is
// independent of the differences. Processing these as scalar measurements one after the
// other is exactly the batch Kalman update, and it keeps the (possibly huge) rate
// variance of the direct model away from every ill-conditioned solve.

#include <Eigen/Core>

namespace vgyro {

class MeasurementSplit {
public:
    // measurementCovariance: per-sample covariance R_d of the N gyro noises (SPD).
    explicit MeasurementSplit(const Eigen::MatrixXd& measurementCovariance);

    int gyroCount() const { return static_cast<int>(commonWeights_.size()); }
    // (N-1) x N: z_d = W y has identity covariance and W 1 = 0.
    const Eigen::MatrixXd& differenceWeights() const { return differenceWeights_; }
    // N: m = w^T y, w = R^-1 1 / (1^T R^-1 1), so w^T 1 = 1 and cov(W y, m) = 0.
    const Eigen::VectorXd& commonWeights() const { return commonWeights_; }
    // Variance of the common-mode reading, 1 / (1^T R^-1 1) [(deg/s)^2].
    double commonVarianceDps2() const { return commonVarianceDps2_; }

private:
    Eigen::MatrixXd differenceWeights_;
    Eigen::VectorXd commonWeights_;
    double commonVarianceDps2_;
};

} // namespace vgyro
