#include "core/filters/steady_state.hpp"

#include "core/filters/covariance_blocks.hpp"
#include "core/filters/kalman_engine.hpp"
#include "core/filters/modal_decomposition.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vgyro {

namespace {

// 2^64 samples is beyond any recording: a doubling that has not converged by then never will.
constexpr int kMaxDoublings = 64;
// The doubling adds A_k^T (...) A_k with A_k the closed loop over 2^k samples; once its
// entries are below 1e-10 every later term is below 1e-20 of the solution.
constexpr double kDecayedClosedLoop = 1e-10;

Eigen::MatrixXd symmetrised(const Eigen::MatrixXd& m) {
    return 0.5 * (m + m.transpose());
}

// The steady prior covariance of P <- (P^-1 + I)^-1 + Q (whitened measured states: R = I),
// by SDA for X = A^T X (I + G X)^-1 A + H with A = I, G = I, H = Q.
std::optional<Eigen::MatrixXd> doubledPriorCovariance(const Eigen::MatrixXd& q) {
    const Eigen::Index m = q.rows();
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(m, m);
    Eigen::MatrixXd a = identity;
    Eigen::MatrixXd g = identity;
    Eigen::MatrixXd h = q;
    for (int k = 0; k < kMaxDoublings; ++k) {
        const Eigen::PartialPivLU<Eigen::MatrixXd> w(identity + g * h);
        const Eigen::MatrixXd wInverseA = w.solve(a);
        const Eigen::MatrixXd wInverseG = w.solve(g);
        h = symmetrised(h + a.transpose() * h * wInverseA);
        g = symmetrised(g + a * wInverseG * a.transpose());
        a = a * wInverseA;
        if (!h.allFinite() || !a.allFinite()) {
            return std::nullopt;
        }
        if (a.cwiseAbs().maxCoeff() <= kDecayedClosedLoop) {
            return h;
        }
    }
    return std::nullopt;
}

// The doubling on each group of measured states that Q does not couple (identical gyros: every
// state alone), which is the doubling on the whole: with A = G = I and H = Q block-diagonal every
// iterate is block-diagonal. It costs the sum of the blocks' cubed sizes instead of M^3.
std::optional<Eigen::MatrixXd> doubledPriorCovarianceByBlocks(const Eigen::MatrixXd& q) {
    const std::vector<std::vector<int>> groups =
        detail::uncoupledStateGroups(q, q, detail::kCouplingTolerance);
    if (groups.size() == 1) {
        return doubledPriorCovariance(q);
    }
    Eigen::MatrixXd prior = Eigen::MatrixXd::Zero(q.rows(), q.cols());
    for (const std::vector<int>& group : groups) {
        const std::optional<Eigen::MatrixXd> block = doubledPriorCovariance(q(group, group));
        if (!block) {
            return std::nullopt;
        }
        prior(group, group) = *block;
    }
    return prior;
}

} // namespace

std::optional<ModalForm> steadyStateByDoubling(const ScalarMeasurementModel& model) {
    const Eigen::Index states = model.stateCount();
    const Eigen::Index measured = model.measurementCount();
    const Eigen::Index unmeasured = states - measured;
    Eigen::MatrixXd qMeasured = model.processCovariance.topLeftCorner(measured, measured);
    if (model.rateState >= 0 && model.rateState < measured) {
        qMeasured(model.rateState, model.rateState) += model.rateIncrementVariance;
    }
    // Whitened: x' = R^-1/2 x, so R' = I and everything is dimensionless.
    const Eigen::VectorXd rSqrt = model.noiseVariance.cwiseSqrt();
    const Eigen::VectorXd rInverseSqrt = rSqrt.cwiseInverse();
    const std::optional<Eigen::MatrixXd> prior = doubledPriorCovarianceByBlocks(
        rInverseSqrt.asDiagonal() * qMeasured * rInverseSqrt.asDiagonal());
    if (!prior) {
        return std::nullopt;
    }
    const Eigen::LLT<Eigen::MatrixXd> priorLlt(*prior);
    const Eigen::LLT<Eigen::MatrixXd> innovationLlt(*prior +
                                                    Eigen::MatrixXd::Identity(measured, measured));
    if (priorLlt.info() != Eigen::Success || innovationLlt.info() != Eigen::Success) {
        return std::nullopt;
    }
    // Posterior (P^-1 + I)^-1 = (I + P)^-1 P: no difference of nearly equal terms, whether P
    // is tiny (slow bias modes) or huge (the rate at large q_omega).
    const Eigen::MatrixXd posteriorMeasured =
        rSqrt.asDiagonal() * symmetrised(innovationLlt.solve(*prior)) * rSqrt.asDiagonal();
    // Unmeasured rows: P+_um = Q_um P^-1 R (the fixed point of P_um <- P_um (P + R)^-1 R + Q_um).
    const Eigen::MatrixXd qUnmeasuredMeasured =
        model.processCovariance.bottomLeftCorner(unmeasured, measured);
    const Eigen::MatrixXd posteriorCross =
        (rInverseSqrt.asDiagonal() *
         priorLlt.solve(rInverseSqrt.asDiagonal() * qUnmeasuredMeasured.transpose()))
            .transpose() *
        model.noiseVariance.asDiagonal();
    // The unmeasured block grows without bound in the recursion and does not enter the
    // gain: any value that keeps P positive definite gives the same filter. Schur
    // complement = the measured states' largest variance, so all columns of L share a scale.
    const Eigen::LLT<Eigen::MatrixXd> posteriorLlt(posteriorMeasured);
    if (posteriorLlt.info() != Eigen::Success) {
        return std::nullopt;
    }
    Eigen::MatrixXd posterior(states, states);
    posterior.topLeftCorner(measured, measured) = posteriorMeasured;
    posterior.bottomLeftCorner(unmeasured, measured) = posteriorCross;
    posterior.topRightCorner(measured, unmeasured) = posteriorCross.transpose();
    posterior.bottomRightCorner(unmeasured, unmeasured) =
        symmetrised(posteriorCross * posteriorLlt.solve(posteriorCross.transpose())) +
        posteriorMeasured.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(unmeasured, unmeasured);
    std::optional<detail::ModalDecomposition> modal =
        detail::modalDecomposition(posterior, model.noiseVariance, model.readingTransform,
                                   model.outputFromState, model.outputFromReading);
    if (!modal) {
        return std::nullopt;
    }
    return std::move(modal->form);
}

ModalForm steadyStateByRecursion(const ScalarMeasurementModel& model, long long maxSamples) {
    const auto engine = detail::makeKalmanEngine(model, true);
    constexpr Eigen::Index kBlock = 4096;
    const Eigen::MatrixXd zeros = Eigen::MatrixXd::Zero(model.readingCount(), kBlock);
    Eigen::VectorXd scratch(kBlock);
    while (!engine->isSteady() && engine->sampleCount() < maxSamples) {
        engine->process(zeros, scratch);
    }
    if (auto form = engine->modalForm()) {
        return *form;
    }
    throw std::runtime_error("the Kalman gain did not converge within " +
                             std::to_string(maxSamples) + " samples");
}

ModalForm convergedModalForm(const ScalarMeasurementModel& model, long long maxSamples) {
    if (std::optional<ModalForm> form = steadyStateByDoubling(model)) {
        return *std::move(form);
    }
    return steadyStateByRecursion(model, maxSamples);
}

} // namespace vgyro
