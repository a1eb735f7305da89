#include "core/filters/modal_decomposition.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace vgyro::detail {

namespace {

// A mode whose measured components are this small against its largest is unobservable:
// its input is rounding noise, which an eigenvalue of 1 would integrate for ever.
constexpr double kUnobservableTolerance = 1e-9;

} // namespace

std::optional<ModalDecomposition> modalDecomposition(const Eigen::MatrixXd& posteriorCovariance,
                                                     const Eigen::VectorXd& noiseVariance,
                                                     const Eigen::MatrixXd& readingTransform,
                                                     const Eigen::VectorXd& outputFromState,
                                                     const Eigen::VectorXd& outputFromReading) {
    const Eigen::LLT<Eigen::MatrixXd> pLlt(posteriorCovariance);
    if (pLlt.info() != Eigen::Success) {
        return std::nullopt;
    }
    const Eigen::Index states = posteriorCovariance.rows();
    const Eigen::Index measured = noiseVariance.size();
    // W = H^T R^-1 H = diag(1/r_j, 0).
    Eigen::VectorXd wDiagonal = Eigen::VectorXd::Zero(states);
    wDiagonal.head(measured) = noiseVariance.cwiseInverse();
    const Eigen::MatrixXd l = pLlt.matrixL();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
        Eigen::MatrixXd::Identity(states, states) - l.transpose() * wDiagonal.asDiagonal() * l);
    if (eig.info() != Eigen::Success) {
        return std::nullopt;
    }
    ModalDecomposition result;
    // A = S diag(lambda) S^-1 with S = L U, S^-1 = U^T L^-1.
    result.modes = l * eig.eigenvectors();
    result.modesInverse =
        eig.eigenvectors().transpose() *
        l.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(states, states));
    ModalForm& form = result.form;
    form.gain = posteriorCovariance.leftCols(measured) * noiseVariance.cwiseInverse().asDiagonal();
    form.modalInput = result.modesInverse * form.gain * readingTransform;
    form.eigenvalues = eig.eigenvalues();
    for (Eigen::Index j = 0; j < states; ++j) {
        const double seen = result.modes.col(j).head(measured).cwiseAbs().maxCoeff();
        if (seen <= kUnobservableTolerance * result.modes.col(j).cwiseAbs().maxCoeff()) {
            form.modalInput.row(j).setZero();
            form.eigenvalues(j) = 1.0;
        }
    }
    form.modalOutput = result.modes.transpose() * outputFromState;
    form.outputFromReading = outputFromReading;
    return result;
}

} // namespace vgyro::detail
