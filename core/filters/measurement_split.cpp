#include "core/filters/measurement_split.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace vgyro {

namespace {

// Adjacent differences y_i - y_{i+1}, the paper's choice of D.
Eigen::MatrixXd adjacentDifferences(int gyroCount) {
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(gyroCount - 1, gyroCount);
    for (int i = 0; i + 1 < gyroCount; ++i) {
        d(i, i) = 1.0;
        d(i, i + 1) = -1.0;
    }
    return d;
}

} // namespace

MeasurementSplit::MeasurementSplit(const Eigen::MatrixXd& measurementCovariance) {
    const auto n = measurementCovariance.rows();
    if (n < 2 || measurementCovariance.cols() != n) {
        throw std::invalid_argument("measurement covariance must be N x N with N >= 2");
    }
    const Eigen::LLT<Eigen::MatrixXd> rLlt(measurementCovariance);
    if (rLlt.info() != Eigen::Success) {
        throw std::invalid_argument("measurement covariance is not positive definite");
    }
    const Eigen::VectorXd rInvOnes = rLlt.solve(Eigen::VectorXd::Ones(n));
    commonVarianceDps2_ = 1.0 / rInvOnes.sum();
    commonWeights_ = rInvOnes * commonVarianceDps2_;

    // R2 = D R D^T = L2 L2^T; W = L2^-1 D whitens the differences.
    const Eigen::MatrixXd d = adjacentDifferences(static_cast<int>(n));
    const Eigen::MatrixXd r2 = d * measurementCovariance * d.transpose();
    const Eigen::LLT<Eigen::MatrixXd> r2Llt(r2);
    differenceWeights_ = r2Llt.matrixL().solve(d);
}

} // namespace vgyro
