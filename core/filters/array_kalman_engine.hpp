#pragma once
// The Kalman engine behind both fusion models. S states, N gyro readings, both fixed at
// compile time where possible (Eigen fixed-size types) or Eigen::Dynamic.
//
// Time-varying path: predict (F = I), then one Joseph-form scalar update per measurement
// of the ScalarMeasurementModel (measurement j sees state j alone), on a P kept exactly symmetric.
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

#include "core/filters/modal_decomposition.hpp"
#include "core/filters/scalar_measurement_model.hpp"

#include <Eigen/Cholesky>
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

    ArrayKalmanEngine(const ScalarMeasurementModel& model, bool steadyStateFastPath)
        : transform_(model.readingTransform)
        , noiseVariance_(model.noiseVariance)
        , processCovariance_(model.processCovariance)
        , rateState_(model.rateState)
        , rateIncrementVariance_(model.rateIncrementVariance)
        , outputFromState_(model.outputFromState)
        , outputFromReading_(model.outputFromReading)
        , toPhysical_(model.toPhysicalState)
        , initialState_(model.initialState)
        , initialCovariance_(model.initialCovariance)
        , allowSteady_(steadyStateFastPath) {
        reset();
    }

    void reset() {
        x_ = initialState_;
        p_ = initialCovariance_;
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
    void setInitialState(const StateVector& x0) { x_ = x0; }

    // A new q takes effect from the next sample; the covariance carries on.
    void setRateIncrementVariance(double q) {
        if (q == rateIncrementVariance_) {
            return;
        }
        rateIncrementVariance_ = q;
        leaveSteadyState();
    }

    // WithLikelihood: also add every sample's innovation cost (see innovationCost).
    template <bool WithLikelihood>
    void process(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                 Eigen::Ref<Eigen::VectorXd> estimate) {
        const Eigen::Index count = readings.cols();
        for (Eigen::Index k = 0; k < count; ++k) {
            const ReadingMap y(readings.col(k).data(), readings.rows());
            estimate(k) =
                steady_ ? steadyStep<WithLikelihood>(y) : timeVaryingStep<WithLikelihood>(y);
            ++samples_;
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
    StateVector state() const { return toPhysical_ * (steady_ ? StateVector(modes_ * zeta_) : x_); }
    const StateMatrix& covariance() const { return p_; }

private:
    Eigen::Index stateCount() const { return processCovariance_.rows(); }
    Eigen::Index measurementCount() const { return noiseVariance_.size(); }

    template <bool WithLikelihood> double timeVaryingStep(const ReadingMap& y) {
        p_ += processCovariance_;
        const MeasurementVector z = transform_ * y;
        for (Eigen::Index j = 0; j < measurementCount(); ++j) {
            if (j == rateState_) {
                updateWithRateIncrement<WithLikelihood>(j, z(j), noiseVariance_(j));
            } else {
                update<WithLikelihood>(j, z(j), noiseVariance_(j));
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
        return outputFromState_.dot(x_) + outputFromReading_.dot(y);
    }

    // Joseph form (I - k h^T) P (I - k h^T)^T + r k k^T for the scalar measurement
    // z = xi_j + v (h = e_j), expanded: P - k a^T - a k^T + s k k^T with a = P e_j,
    // s = a_j + r, k = a / s; applied as the symmetric rank-2 update
    // P + k u^T + u k^T with u = s k / 2 - a. k_i u_j + u_i k_j is the same sum either
    // way round, so P stays exactly symmetric.
    template <bool WithLikelihood> void update(Eigen::Index j, double z, double r) {
        const StateVector a = p_.col(j);
        const double s = a(j) + r;
        const double sInverse = 1.0 / s; // one division, not one per state
        const StateVector k = a * sInverse;
        const double innovation = z - x_(j);
        if constexpr (WithLikelihood) {
            varianceProduct_ *= s;
            innovationCost_ += innovation * innovation * sInverse;
        }
        x_ += k * innovation;
        addSymmetricRank2(k, 0.5 * s * k - a);
    }

    // The same update for a prior covariance P + q e_j e_j^T, q the rate increment variance
    // not yet added. With alpha = P e_j, s0 = alpha_j + r: a = alpha + q e_j, s = s0 + q,
    // k = a / s, and the Joseph form becomes P - k alpha^T - alpha k^T + s0 k k^T + q m m^T
    // with m = (I - k e_j^T) e_j = (s0 e_j - alpha) / s: every term is bounded, nothing of
    // size q cancels.
    template <bool WithLikelihood>
    void updateWithRateIncrement(Eigen::Index j, double z, double r) {
        const double q = rateIncrementVariance_;
        const StateVector alpha = p_.col(j);
        const double s0 = alpha(j) + r;
        const double sInverse = 1.0 / (s0 + q);
        StateVector k = alpha * sInverse;
        k(j) += q * sInverse;
        // Not e_j - k: its j-th entry 1 - (alpha_j + q) / s would cancel to nothing.
        StateVector m = -alpha * sInverse;
        m(j) += s0 * sInverse;
        m *= std::sqrt(q); // q m m^T as (sqrt(q) m)(sqrt(q) m)^T: exactly symmetric
        const double innovation = z - x_(j);
        if constexpr (WithLikelihood) {
            varianceProduct_ *= s0 + q;
            innovationCost_ += innovation * innovation * sInverse;
        }
        x_ += k * innovation;
        addSymmetricRank2(k, 0.5 * s0 * k - alpha);
        for (Eigen::Index c = 0; c < stateCount(); ++c) {
            p_.col(c) += m(c) * m;
        }
    }

    // P += k u^T + u k^T, column by column (vectorised, no temporary matrices).
    void addSymmetricRank2(const StateVector& k, const StateVector& u) {
        const Eigen::Index n = stateCount();
        double* p = p_.data();
        const double* kd = k.data();
        const double* ud = u.data();
        for (Eigen::Index c = 0; c < n; ++c) {
            for (Eigen::Index r = 0; r < n; ++r) {
                p[c * n + r] += ud[c] * kd[r] + kd[c] * ud[r];
            }
        }
    }

    // K = P H^T R^-1 with H = [I_M 0].
    GainMatrix gain() const {
        return p_.leftCols(measurementCount()) * noiseVariance_.cwiseInverse().asDiagonal();
    }

    // The gain K = P H^T R^-1 does not depend on P along unobservable directions (which
    // grow without bound). It converges geometrically, so what is left to go is about
    // change / (1 - ratio) with ratio the shrink of the change between checks: switch
    // when that is below the tolerance, or when the change is down to the rounding noise
    // of P's largest entries. Slow bias modes make the ratio close to 1 and so wait longer.
    void checkConvergence() {
        const GainMatrix k = gain();
        const double scale = k.cwiseAbs().maxCoeff();
        const double change = (k - lastGain_).cwiseAbs().maxCoeff();
        lastGain_ = k;
        const double roundingFloor = 64.0 * std::numeric_limits<double>::epsilon() *
                                     p_.cwiseAbs().maxCoeff() *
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

    // Runs once per convergence, on dynamic-size matrices: one instantiation of the
    // eigensolver serves every array size (and keeps compile times sane).
    void enterSteadyState() {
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

    static constexpr long long kGainCheckInterval = 16;
    static constexpr double kRelativeGainTolerance = 1e-12;
    static constexpr int kQuietChecksToConverge = 4;

    // The model, in fixed-size form.
    TransformMatrix transform_;
    MeasurementVector noiseVariance_;
    StateMatrix processCovariance_;
    int rateState_;
    double rateIncrementVariance_;
    StateVector outputFromState_;
    ReadingVector outputFromReading_;
    StateMatrix toPhysical_;
    StateVector initialState_;
    StateMatrix initialCovariance_;
    bool allowSteady_;

    // Time-varying filter.
    StateVector x_;
    StateMatrix p_;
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
