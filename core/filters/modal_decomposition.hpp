#pragma once
// The steady-state filter of a ScalarMeasurementModel in modal form (Bayard and Ploen, paper
// eq. 9), built from a converged posterior covariance. Shared by the engine's switch to its
// fast path and by the doubling solver, so both give the same realisation.

#include "core/filters/scalar_measurement_model.hpp"

#include <Eigen/Core>
#include <optional>

namespace vgyro::detail {

struct ModalDecomposition {
    Eigen::MatrixXd modes;        // S x S, column j: A s_j = lambda_j s_j, A = I - K H
    Eigen::MatrixXd modesInverse; // S x S
    ModalForm form;
};

// x_k = A x_(k-1) + K T y_k with K = P H^T R^-1, H = [I_M 0], R = diag(noiseVariance) and P
// the posterior covariance (S x S). A is similar to the symmetric I - L^T W L (P = L L^T,
// W = H^T R^-1 H), so it is diagonalised with an orthogonal eigensolver. Unobservable modes
// (H s_j = 0) get eigenvalue 1 and no input. nullopt when P is not positive definite or the
// eigensolver fails.
std::optional<ModalDecomposition> modalDecomposition(const Eigen::MatrixXd& posteriorCovariance,
                                                     const Eigen::VectorXd& noiseVariance,
                                                     const Eigen::MatrixXd& readingTransform,
                                                     const Eigen::VectorXd& outputFromState,
                                                     const Eigen::VectorXd& outputFromReading);

} // namespace vgyro::detail
