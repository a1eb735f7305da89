#pragma once
// The Kalman engine behind both fusion models. S states, N gyro readings, both fixed at
// compile time where possible (Eigen fixed-size types) or Eigen::Dynamic.
//
// Time-varying path: predict (F = I), then one Joseph-form scalar update per measurement
// of the ScalarMeasurementModel (measurement j sees state j alone), on a P kept exactly symmetric
// (scalar_joseph_update.hpp). When the process and initial covariances are block-diagonal
// (identical gyros), P stays so and is kept as its blocks (covariance_blocks.hpp): a sample then
// costs O(N) updates instead of O(N^3) (plus the N x N reading transform); the steady-state
// check reads the blocks too, and the dense P and x are written out only for the switch to the
// steady state and the accessors. Else, at run-time sizes (N > 8), the dense P is updated on its
// lower triangle alone and mirrored only for readers of the whole of it (the gain check, the
// switch to the steady state, the accessors).
// The rate random walk's increment variance q is not added to P: the direct model can ask for q ~
// 1e14 (deg/s)^2 per sample while the gyro noise is ~1e-4, and P + q would lose every digit that
// matters. The covariance is carried as P + q e e^T and only the one measurement that sees the rate
// (the common mode) absorbs q, in a form without cancellation.
//
// Steady-state path: once the gain has converged the filter is x_k = A x_{k-1} + B y_k
// with constant A = I - K H. A is similar to the symmetric I - L^T W L (P = L L^T,
// W = H^T R^-1 H), so it is diagonalised with an orthogonal eigensolver (Bayard and
// Ploen's modal form) and each sample costs one N-vector product per mode.
//
// Likelihood (on request, process<true>): the scalar innovations v_j = z_j - xi_j(prior) with
// variances s_j are independent given the past, so sum_j (log s_j + v_j^2 / s_j) is
// log det S + v^T S^-1 v of the batch innovation (S = H P H^T + R, factored by the sequential
// updates). In the steady state S is constant: the innovation is whitened with its Cholesky
// factor, w = L^-1 (T y - H x_prior), and the sample adds log det S + |w|^2.

#include "core/filters/covariance_blocks.hpp"
#include "core/filters/kalman_engine.hpp"
#include "core/filters/modal_decomposition.hpp"
#include "core/filters/scalar_joseph_update.hpp"
#include "core/filters/scalar_measurement_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace vgyro::detail {

template <int S, int N, int M> class ArrayKalmanEngine {
public:
    using StateVector = Eigen::Matrix<double, S, 1>;
    using StateMatrix = Eigen::Matrix<double, S, S>;
    using ReadingVector = Eigen::Matrix<double, N, 1>;
    using ReadingMap = Eigen::Map<const ReadingVector>;
    using MeasurementVector = Eigen::Matrix<double, M, 1>;
    using GainMatrix = Eigen::Matrix<double, S, M>;
    using TransformMatrix = Eigen::Matrix<double, M, N>;
    using InputMatrix = Eigen::Matrix<double, S, N>;
    using InnovationFromState = Eigen::Matrix<double, M, S>;

    ArrayKalmanEngine(const ScalarMeasurementModel& model, bool steadyStateFastPath,
                      CovarianceLayout layout = CovarianceLayout::Automatic)
        : transform_(model.readingTransform)
        , noiseVariance_(model.noiseVariance)
        , processCovariance_(model.processCovariance)
        , rateState_(model.rateState)
        , rateIncrementVariance_(model.rateIncrementVariance)
        , rateIncrementRoot_(std::sqrt(model.rateIncrementVariance))
        , outputFromState_(model.outputFromState)
        , outputFromReading_(model.outputFromReading)
        , toPhysical_(model.toPhysicalState)
        , initialState_(model.initialState)
        , initialCovariance_(model.initialCovariance)
        , allowSteady_(steadyStateFastPath) {
        if (layout == CovarianceLayout::Automatic) {
            blocks_ = CovarianceBlocks::find(processCovariance_, initialCovariance_,
                                             outputFromState_, noiseVariance_, rateState_);
        }
        const Eigen::Index states = stateCount();
        scratchA_.resize(states);
        scratchK_.resize(states);
        scratchU_.resize(states);
        if constexpr (kTransformBlock > 1) {
            measurements_.resize(measurementCount(), kTransformBlock);
        } else {
            z_.resize(measurementCount());
        }
        reset();
    }

    void reset() {
        x_ = initialState_;
        p_ = initialCovariance_;
        if (blocks_) {
            blocks_->assign(p_, x_);
        }
        steady_ = false;
        samples_ = 0;
        steadySince_ = -1;
        lastGain_.setZero(stateCount(), measurementCount());
        lastChange_ = 0.0;
        quietChecks_ = 0;
        innovationCost_ = 0.0;
        varianceProduct_ = 1.0;
        varianceExponent_ = 0;
    }

    // For an initial state that depends on the data (rate = mean of the first reading).
    void setInitialState(const StateVector& x0) {
        x_ = x0;
        if (blocks_) {
            blocks_->assignState(x_);
        }
    }

    // A new q takes effect from the next sample; the covariance carries on.
    void setRateIncrementVariance(double q) {
        if (q == rateIncrementVariance_) {
            return;
        }
        rateIncrementVariance_ = q;
        rateIncrementRoot_ = std::sqrt(q);
        leaveSteadyState();
    }

    // WithLikelihood: also add every sample's innovation cost (see innovationCost).
    template <bool WithLikelihood>
    void process(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                 Eigen::Ref<Eigen::VectorXd> estimate) {
        const Eigen::Index count = readings.cols();
        Eigen::Index k = 0;
        while (k < count) {
            if (steady_) {
                estimate(k) =
                    steadyStep<WithLikelihood>(ReadingMap(readings.col(k).data(), readings.rows()));
                ++samples_;
                ++k;
                continue;
            }
            const Eigen::Index length = std::min(kTransformBlock, count - k);
            transformReadings(readings, k, length);
            for (Eigen::Index i = 0; i < length && !steady_; ++i, ++k) {
                estimate(k) = timeVaryingStep<WithLikelihood>(
                    ReadingMap(readings.col(k).data(), readings.rows()), measurement(i));
                ++samples_;
            }
        }
    }

    // Sum over the samples processed with the likelihood since the last reset of
    // log det S_k + v_k^T S_k^-1 v_k (innovations of z = T y; S_k their covariance).
    double innovationCost() const {
        return innovationCost_ + std::log(varianceProduct_) +
               static_cast<double>(varianceExponent_) * std::numbers::ln2;
    }

    bool isSteady() const { return steady_; }
    long long sampleCount() const { return samples_; }
    long long steadySinceSample() const { return steadySince_; }
    // The steady-state filter, once the gain has converged.
    std::optional<ModalForm> modalForm() const {
        if (!steady_) {
            return std::nullopt;
        }
        return form_;
    }
    // Physical state (biases, rate) in deg/s.
    StateVector state() const {
        return toPhysical_ * (steady_ ? StateVector(modes_ * zeta_) : timeVaryingState());
    }
    StateMatrix covariance() const {
        StateMatrix p = p_;
        if (blocks_) {
            blocks_->copyCovarianceTo(p);
        } else {
            completeDenseCovariance(p);
        }
        return p;
    }
    // Whether the time-varying filter runs on covariance blocks.
    bool hasCovarianceBlocks() const { return blocks_.has_value(); }

private:
    Eigen::Index stateCount() const { return processCovariance_.rows(); }
    Eigen::Index measurementCount() const { return noiseVariance_.size(); }

    StateVector timeVaryingState() const {
        StateVector x = x_;
        if (blocks_) {
            blocks_->copyStateTo(x);
        }
        return x;
    }

    // The dense covariance's upper triangle, where the updates leave it stale.
    void completeDenseCovariance(StateMatrix& p) const {
        if constexpr (kDensePart == StoredPart::Lower) {
            mirrorLowerTriangle<S>(p.data(), stateCount());
        }
    }

    // The whole dense P and x (from the blocks, or P's upper triangle from its lower one), for
    // the switch to the steady state.
    void writeOutCovariance() {
        if (blocks_) {
            blocks_->copyCovarianceTo(p_);
            blocks_->copyStateTo(x_);
        } else {
            completeDenseCovariance(p_);
        }
    }

    // z = T y of the samples first .. first + length - 1: at run-time sizes one matrix product
    // for the block (T is read once, not once a sample), else the sample's own product.
    void transformReadings(const Eigen::Ref<const Eigen::MatrixXd>& readings, Eigen::Index first,
                           Eigen::Index length) {
        if constexpr (kTransformBlock > 1) {
            measurements_.leftCols(length).noalias() =
                transform_ * readings.middleCols(first, length);
        } else {
            z_.noalias() = transform_ * ReadingMap(readings.col(first).data(), readings.rows());
        }
    }

    // z of sample i of the block transformReadings last did.
    const double* measurement(Eigen::Index i) const {
        if constexpr (kTransformBlock > 1) {
            return measurements_.col(i).data();
        } else {
            return z_.data();
        }
    }

    template <bool WithLikelihood>
    double timeVaryingStep(const ReadingMap& y, const double* __restrict z) {
        if (blocks_) {
            blocks_->addProcessCovariance();
            blocks_->updateAll(z, rateIncrementVariance_, rateIncrementRoot_);
            for (Eigen::Index j = 0; j < measurementCount(); ++j) {
                addToLikelihood<WithLikelihood>(blocks_->innovation(j)); // in measurement order
            }
        } else {
            p_ += processCovariance_;
            for (Eigen::Index j = 0; j < measurementCount(); ++j) {
                addToLikelihood<WithLikelihood>(
                    j == rateState_
                        ? josephUpdateWithRateIncrement<S, kDensePart>(
                              p_.data(), x_.data(), stateCount(), j, z[j], noiseVariance_(j),
                              rateIncrementVariance_, rateIncrementRoot_, scratch())
                        : josephUpdate<S, kDensePart>(p_.data(), x_.data(), stateCount(), j, z[j],
                                                      noiseVariance_(j), scratch()));
            }
        }
        if constexpr (WithLikelihood) {
            // sum ln s_j as ln of their product, one frexp per sample instead of a log per
            // update: mantissa in [0.5, 1), exponent counted apart, so it never overflows.
            int exponent = 0;
            varianceProduct_ = std::frexp(varianceProduct_, &exponent);
            varianceExponent_ += exponent;
        }
        if (allowSteady_ && (samples_ + 1) % kGainCheckInterval == 0) {
            checkConvergence();
        }
        const double fromState = blocks_ ? blocks_->output() : outputFromState_.dot(x_);
        return fromState + outputFromReading_.dot(y);
    }

    template <bool WithLikelihood> void addToLikelihood(ScalarInnovation innovation) {
        if constexpr (WithLikelihood) {
            varianceProduct_ *= innovation.variance;
            innovationCost_ += innovation.normalisedSquare;
        }
    }

    UpdateScratch scratch() { return {scratchA_.data(), scratchK_.data(), scratchU_.data()}; }

    // K = P H^T R^-1 with H = [I_M 0].
    GainMatrix gain() const {
        return p_.leftCols(measurementCount()) * noiseVariance_.cwiseInverse().asDiagonal();
    }

    // The gain K = P H^T R^-1 does not depend on P along unobservable directions (which
    // grow without bound). It converges geometrically, so what is left to go is about
    // change / (1 - ratio) with ratio the shrink of the change between checks: switch
    // when that is below the tolerance, or when the change is down to the rounding noise
    // of P's largest entries. Slow bias modes make the ratio close to 1 and so wait longer.
    // Not inlined: it runs once per kGainCheckInterval samples, and the flattened per-sample
    // loop (kalman_engine.cpp) would otherwise copy it and the switch to the steady state (a
    // Cholesky factor, triangular solves) into each of its target clones, which tripled the
    // build time of the engine.
    [[gnu::noinline]] void checkConvergence() {
        const GainSummary summary =
            blocks_ ? blocks_->gainSummary(noiseVariance_) : denseGainSummary();
        const double scale = summary.largestGain;
        const double change = summary.largestChange;
        const double roundingFloor = 64.0 * std::numeric_limits<double>::epsilon() *
                                     summary.largestCovariance *
                                     noiseVariance_.cwiseInverse().maxCoeff();
        const double ratio = lastChange_ > 0.0 ? change / lastChange_ : 1.0;
        lastChange_ = change;
        const bool atRoundingNoise = change <= roundingFloor;
        const bool closeEnough =
            ratio < 1.0 && change / (1.0 - ratio) <= kRelativeGainTolerance * scale;
        quietChecks_ = (atRoundingNoise || closeEnough) ? quietChecks_ + 1 : 0;
        if (quietChecks_ >= kQuietChecksToConverge) {
            enterSteadyState();
        }
    }

    GainSummary denseGainSummary() {
        completeDenseCovariance(p_);
        const GainMatrix k = gain();
        const GainSummary summary{k.cwiseAbs().maxCoeff(), (k - lastGain_).cwiseAbs().maxCoeff(),
                                  p_.cwiseAbs().maxCoeff()};
        lastGain_ = k;
        return summary;
    }

    // Runs once per convergence, on dynamic-size matrices: one instantiation of the
    // eigensolver serves every array size (and keeps compile times sane).
    void enterSteadyState() {
        writeOutCovariance();
        const std::optional<ModalDecomposition> modal = modalDecomposition(
            p_, noiseVariance_, transform_, outputFromState_, outputFromReading_);
        if (!modal) {
            return; // keep the time-varying filter, which is always right
        }
        modes_ = modal->modes;
        form_ = modal->form;
        modalInput_ = form_.modalInput;
        eigenvalues_ = form_.eigenvalues;
        modalOutput_ = form_.modalOutput;
        zeta_ = modal->modesInverse * Eigen::VectorXd(x_);
        steadyInnovation();
        steady_ = true;
        steadySince_ = samples_ + 1;
    }

    // The model changed: back to the time-varying filter, and convergence starts anew.
    void leaveSteadyState() {
        if (steady_) {
            x_ = modes_ * zeta_;
            if (blocks_) {
                blocks_->assignState(x_);
            }
            steady_ = false;
            steadySince_ = -1;
        }
        quietChecks_ = 0;
        lastChange_ = 0.0;
    }

    // The constant innovation covariance from here on, S = H (P + Q + q e e^T) H^T + R with
    // P the posterior just reached, factored as L L^T: the whitened innovation is
    // w = L^-1 T y - L^-1 H X zeta_prior (X the modes). Small dynamic matrices, once.
    void steadyInnovation() {
        const Eigen::Index m = measurementCount();
        Eigen::MatrixXd prior = Eigen::MatrixXd(p_ + processCovariance_).topLeftCorner(m, m);
        if (rateState_ >= 0) {
            prior(rateState_, rateState_) += rateIncrementVariance_;
        }
        prior.diagonal() += Eigen::VectorXd(noiseVariance_);
        const Eigen::LLT<Eigen::MatrixXd> factor(prior);
        const Eigen::MatrixXd l = factor.matrixL();
        steadyLogDet_ = 2.0 * l.diagonal().array().log().sum();
        whitenedFromReading_ = l.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd(transform_));
        whitenedFromModes_ = l.triangularView<Eigen::Lower>().solve(
            Eigen::MatrixXd(Eigen::MatrixXd(modes_).topRows(m)));
    }

    template <bool WithLikelihood> double steadyStep(const ReadingMap& y) {
        if constexpr (WithLikelihood) {
            const MeasurementVector w = whitenedFromReading_ * y - whitenedFromModes_ * zeta_;
            innovationCost_ += steadyLogDet_ + w.squaredNorm();
        }
        zeta_ = eigenvalues_.cwiseProduct(zeta_) + modalInput_ * y;
        return modalOutput_.dot(zeta_) + outputFromReading_.dot(y);
    }

    // The triangle halves an update's work at run-time sizes; at fixed ones (<= 10 states) the
    // full square's loops unroll and vectorise whole and are faster (N = 6 different gyros:
    // 2.9 M samples/s full, 2.0 M on the triangle). Both give the same bits.
    static constexpr StoredPart kDensePart =
        S == Eigen::Dynamic ? StoredPart::Lower : StoredPart::Full;
    // Samples whose readings are transformed by one matrix product at run-time sizes (at N = 256
    // about 5 times cheaper than a matrix-vector product a sample); fixed sizes keep theirs.
    static constexpr Eigen::Index kTransformBlock = N == Eigen::Dynamic ? 64 : 1;
    static constexpr long long kGainCheckInterval = 16;
    static constexpr double kRelativeGainTolerance = 1e-12;
    static constexpr int kQuietChecksToConverge = 4;

    // The model, in fixed-size form.
    TransformMatrix transform_;
    MeasurementVector noiseVariance_;
    StateMatrix processCovariance_;
    int rateState_;
    double rateIncrementVariance_;
    double rateIncrementRoot_; // sqrt(q), for the update that absorbs q
    StateVector outputFromState_;
    ReadingVector outputFromReading_;
    StateMatrix toPhysical_;
    StateVector initialState_;
    StateMatrix initialCovariance_;
    bool allowSteady_;

    // Time-varying filter: x and P, or their blocks (then x_ and p_ are written out from them
    // only at the switch to the steady state), and scratch vectors for the updates.
    StateVector x_;
    StateMatrix p_;
    std::optional<CovarianceBlocks> blocks_;
    MeasurementVector z_;          // z = T y of one sample (fixed sizes only)
    Eigen::MatrixXd measurements_; // z of a block of samples (run-time sizes only)
    StateVector scratchA_;
    StateVector scratchK_;
    StateVector scratchU_;
    bool steady_ = false;
    long long samples_ = 0;
    long long steadySince_ = -1;
    GainMatrix lastGain_;
    double lastChange_ = 0.0;
    int quietChecks_ = 0;

    // Steady-state filter: as computed, and in fixed-size copies for the per-sample loop.
    ModalForm form_;
    StateMatrix modes_;
    InputMatrix modalInput_;
    StateVector eigenvalues_;
    StateVector modalOutput_;
    StateVector zeta_;

    // Likelihood: the running cost (quadratic terms and ln det S of the steady state), the
    // time-varying innovation variances' product as mantissa and binary exponent, and the
    // steady state's innovation whitening.
    double innovationCost_ = 0.0;
    double varianceProduct_ = 1.0;
    long long varianceExponent_ = 0;
    double steadyLogDet_ = 0.0;
    TransformMatrix whitenedFromReading_;
    InnovationFromState whitenedFromModes_;
};

} // namespace vgyro::detail
