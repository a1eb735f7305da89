#pragma once
// A linear Gaussian state-space model in the form the array Kalman engine runs fast:
// random-walk states (F = I) in coordinates where each of the M scalar measurements
// z = T y sees exactly one state, z_j = xi_j + v_j with independent v_j. Then a = P h is
// a column of P and an update costs one rank-1 correction.

#include <Eigen/Core>

namespace vgyro {

struct ScalarMeasurementModel {
    Eigen::MatrixXd readingTransform;  // M x N: z = T y
    Eigen::VectorXd noiseVariance;     // M: var(v_j) [(deg/s)^2]
    Eigen::MatrixXd processCovariance; // S x S per-sample process noise, without q below
    // The rate random walk's per-sample increment variance q = sigma_omega^2 T, added to
    // state rateState only (-1: none). Kept apart from P: see ArrayKalmanEngine.
    int rateState = -1;
    double rateIncrementVariance = 0.0;
    // Fused output = outputFromState^T xi + outputFromReading^T y.
    Eigen::VectorXd outputFromState;   // S
    Eigen::VectorXd outputFromReading; // N
    Eigen::MatrixXd toPhysicalState;   // S x S: physical state (biases, rate) = X xi
    Eigen::VectorXd initialState;      // S
    Eigen::MatrixXd initialCovariance; // S x S

    int stateCount() const { return static_cast<int>(processCovariance.rows()); }
    int readingCount() const { return static_cast<int>(readingTransform.cols()); }
    int measurementCount() const { return static_cast<int>(readingTransform.rows()); }
};

// A converged filter in modal form (paper eq. 9): per mode j,
// zeta_j(k) = lambda_j zeta_j(k-1) + g_j^T y_k, and the output is
// sum_j c_j zeta_j(k) + d^T y_k.
struct ModalForm {
    Eigen::VectorXd eigenvalues;       // lambda_j, S
    Eigen::MatrixXd modalInput;        // S x N, row j is g_j^T
    Eigen::VectorXd modalOutput;       // c, S
    Eigen::VectorXd outputFromReading; // d, N
    // The steady-state Kalman gain K = P H^T R^-1 (P posterior) in the model's coordinates:
    // S x M, one column per scalar measurement.
    Eigen::MatrixXd gain;
};

} // namespace vgyro
