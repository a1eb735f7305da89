// Tests of the fusion filters (docs/model.md, models 1 and 2): the fast engine against a plain
// textbook dense Kalman filter written here, a closed-form steady gain, the invariants of
// the steady-state path, streaming, parameter changes and errors, and the paper's
// qualitative results on its simulated scenarios.

#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "core/sim/scenarios.hpp"
#include "tests/core/array_spec.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {
namespace {

// ---------------------------------------------------------------- independent helpers

using test::arwToDpsPerSqrtHz;
using test::rrwToDpsPerSqrtS;
using test::sigmaOmegaDpsPerSqrtS;

// A named array (gtest prints the name).
struct ArrayCase : test::ArraySpec {
    ArrayCase(std::string caseName, std::vector<double> arw, std::vector<double> rrw,
              double correlationRho, double sampleRateHz)
        : ArraySpec{std::move(arw), std::move(rrw), correlationRho, sampleRateHz}
        , name(std::move(caseName)) {}
    std::string name;
};

// gtest prints parameters by name rather than as bytes.
void PrintTo(const ArrayCase& c, std::ostream* os) {
    *os << c.name;
}

ArrayCase identicalCase(int n, double fsHz, double arw, double rrw) {
    return ArrayCase{"identical", std::vector<double>(static_cast<std::size_t>(n), arw),
                     std::vector<double>(static_cast<std::size_t>(n), rrw), 0.0, fsHz};
}

// A simulated recording of the case: a sine on an offset, non-zero turn-on biases.
Recording simulate(const ArrayCase& c, double durationS, std::uint64_t seed,
                   const RateProfile& input = RateProfile::sine(20.0, 0.3, 0.2, 10.0)) {
    Eigen::VectorXd bias(c.size());
    for (Eigen::Index i = 0; i < c.size(); ++i) {
        bias(i) = 0.2 * std::sin(1.7 * static_cast<double>(i) + 0.3);
    }
    return simulateArray(SimulationSpec{c.model(), input, durationS, seed, bias});
}

// Adjacent differences y_i - y_(i+1) (the paper's D).
Eigen::MatrixXd differenceMatrix(Eigen::Index n) {
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n - 1, n);
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        d(i, i) = 1.0;
        d(i, i + 1) = -1.0;
    }
    return d;
}

// The textbook discrete Kalman filter, dense and slow: F = I, P = P + Q,
// K = P H^T (H P H^T + R)^-1, x += K (z - H x), Joseph-form covariance update.
class DenseKalmanFilter {
public:
    DenseKalmanFilter(Eigen::MatrixXd h, Eigen::MatrixXd r, Eigen::VectorXd processVariance,
                      Eigen::VectorXd x0, Eigen::MatrixXd p0)
        : h_(std::move(h))
        , r_(std::move(r))
        , q_(std::move(processVariance))
        , x_(std::move(x0))
        , p_(std::move(p0)) {}

    void step(const Eigen::VectorXd& z) {
        p_.diagonal() += q_;
        const Eigen::MatrixXd s = h_ * p_ * h_.transpose() + r_;
        const Eigen::LLT<Eigen::MatrixXd> sLlt(s);
        // K = P H^T S^-1 = (S^-1 H P)^T, P and S symmetric.
        k_ = sLlt.solve(h_ * p_).transpose();
        // Gaussian log-likelihood of z given the past: -1/2 (ln det S + v^T S^-1 v + m ln 2 pi).
        const Eigen::VectorXd innovation = z - h_ * x_;
        const Eigen::MatrixXd l = sLlt.matrixL();
        logLikelihood_ -=
            0.5 * (2.0 * l.diagonal().array().log().sum() + innovation.dot(sLlt.solve(innovation)) +
                   static_cast<double>(z.size()) * std::log(2.0 * kPi));
        x_ += k_ * innovation;
        const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(p_.rows(), p_.cols()) - k_ * h_;
        p_ = a * p_ * a.transpose() + k_ * r_ * k_.transpose();
    }

    void setProcessVariance(Eigen::Index i, double q) { q_(i) = q; }
    const Eigen::VectorXd& state() const { return x_; }
    const Eigen::MatrixXd& gain() const { return k_; }
    double logLikelihood() const { return logLikelihood_; }

private:
    static constexpr double kPi = 3.14159265358979323846;
    double logLikelihood_ = 0.0;
    Eigen::MatrixXd h_;
    Eigen::MatrixXd r_;
    Eigen::VectorXd q_;
    Eigen::VectorXd x_;
    Eigen::MatrixXd p_;
    Eigen::MatrixXd k_;
};

// Model 1 in physical coordinates: X = [b_1 .. b_N, omega], H = [I | 1], R = R_d,
// Q_d = diag(sigma_b^2 T, sigma_omega^2 T), P0 = diag(biasVar, rateVar).
DenseKalmanFilter directReference(const ArrayCase& c, double qOmega, const FilterOptions& options,
                                  const Eigen::VectorXd& firstSample) {
    const Eigen::Index n = c.size();
    Eigen::MatrixXd h(n, n + 1);
    h << Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Ones(n);
    Eigen::VectorXd q(n + 1);
    const double sigmaOmega = sigmaOmegaDpsPerSqrtS(qOmega);
    q << c.biasIncrementVariance(), sigmaOmega * sigmaOmega * c.periodS();
    Eigen::VectorXd p0Diagonal = Eigen::VectorXd::Constant(n + 1, options.initialBiasVarianceDps2);
    p0Diagonal(n) = options.initialRateVarianceDps2;
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n + 1);
    if (options.initialState == InitialStateMode::FirstSample) {
        x0(n) = firstSample.mean();
    }
    return DenseKalmanFilter(h, c.noiseCovariancePerSample(), q, x0,
                             Eigen::MatrixXd(p0Diagonal.asDiagonal()));
}

Eigen::VectorXd runDirectReference(DenseKalmanFilter& kf, const Eigen::MatrixXd& rates) {
    Eigen::VectorXd out(rates.cols());
    for (Eigen::Index k = 0; k < rates.cols(); ++k) {
        kf.step(rates.col(k));
        out(k) = kf.state()(rates.rows());
    }
    return out;
}

// Model 2: X = b, z = D y, H = D, R2 = D R_d D^T, P0 = biasVar I, x0 = 0.
DenseKalmanFilter differencingReference(const ArrayCase& c, const FilterOptions& options) {
    const Eigen::Index n = c.size();
    const Eigen::MatrixXd d = differenceMatrix(n);
    return DenseKalmanFilter(d, d * c.noiseCovariancePerSample() * d.transpose(),
                             c.biasIncrementVariance(), Eigen::VectorXd::Zero(n),
                             options.initialBiasVarianceDps2 * Eigen::MatrixXd::Identity(n, n));
}

// omega_hat = mean(y - b_hat) (paper eq. 19); biasHistory receives b_hat per sample if given.
Eigen::VectorXd runDifferencingReference(DenseKalmanFilter& kf, const Eigen::MatrixXd& rates,
                                         Eigen::MatrixXd* biasHistory = nullptr) {
    const Eigen::MatrixXd d = differenceMatrix(rates.rows());
    Eigen::VectorXd out(rates.cols());
    if (biasHistory != nullptr) {
        biasHistory->resize(rates.rows(), rates.cols());
    }
    for (Eigen::Index k = 0; k < rates.cols(); ++k) {
        kf.step(d * rates.col(k));
        out(k) = (rates.col(k) - kf.state()).mean();
        if (biasHistory != nullptr) {
            biasHistory->col(k) = kf.state();
        }
    }
    return out;
}

Eigen::VectorXd runFilter(FusionFilter& filter, const Eigen::MatrixXd& rates) {
    Eigen::VectorXd out(rates.cols());
    filter.process(rates, out);
    return out;
}

double maxAbs(const Eigen::VectorXd& x) {
    return x.cwiseAbs().maxCoeff();
}

// max |a - b| relative to the signal's scale (at least 1 deg/s).
double relativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, maxAbs(b));
}

double mean(const Eigen::VectorXd& x) {
    return x.mean();
}

double stddev(const Eigen::VectorXd& x) {
    return std::sqrt((x.array() - x.mean()).square().sum() / static_cast<double>(x.size()));
}

const char* modeName(InitialStateMode mode) {
    return mode == InitialStateMode::Zero ? "Zero" : "FirstSample";
}

// ---------------------------------------------------------------- 1. dense reference

std::vector<ArrayCase> referenceCases() {
    return {
        identicalCase(6, 200.0, 6.0, 300.0),
        ArrayCase{"three different", {3.0, 6.0, 12.0}, {100.0, 600.0, 2000.0}, 0.0, 100.0},
        ArrayCase{
            "four correlated", {5.0, 6.0, 7.0, 8.0}, {400.0, 500.0, 300.0, 800.0}, 0.3, 100.0},
        ArrayCase{"ten (dynamic size)",
                  {4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0},
                  {200.0, 250.0, 300.0, 350.0, 400.0, 200.0, 250.0, 300.0, 350.0, 400.0},
                  0.0,
                  100.0},
        ArrayCase{"two", {6.0, 9.0}, {300.0, 1000.0}, 0.0, 100.0},
    };
}

class AgainstDenseReference : public ::testing::TestWithParam<ArrayCase> {};

TEST_P(AgainstDenseReference, DirectFilterMatchesTextbookFilter) {
    const ArrayCase c = GetParam();
    const Recording rec = simulate(c, 3000.0 / c.fsHz, 11);
    // q_omega 10: sigma_omega^2 is comparable to s_b^2 (DC gain < 1); 1e5: omega nearly free.
    for (double qOmega : {10.0, 1e2, 1e3, 1e5}) {
        for (InitialStateMode mode : {InitialStateMode::Zero, InitialStateMode::FirstSample}) {
            SCOPED_TRACE("q_omega " + std::to_string(qOmega) + ", " + modeName(mode));
            FilterOptions options;
            options.initialState = mode;
            options.steadyStateFastPath = false;
            if (mode == InitialStateMode::FirstSample) {
                options.initialBiasVarianceDps2 = 0.3; // P0 other than the defaults
                options.initialRateVarianceDps2 = 20.0;
            }
            DirectFilter filter(c.model(), qOmega, options);
            const Eigen::VectorXd fast = runFilter(filter, rec.ratesDps);
            DenseKalmanFilter kf = directReference(c, qOmega, options, rec.ratesDps.col(0));
            const Eigen::VectorXd slow = runDirectReference(kf, rec.ratesDps);
            EXPECT_LT(relativeDifference(fast, slow), 1e-9);
            // The whole state [b; omega], not only the output.
            EXPECT_LT((filter.state() - kf.state()).cwiseAbs().maxCoeff(),
                      1e-9 * std::max(1.0, kf.state().cwiseAbs().maxCoeff()));
            EXPECT_FALSE(filter.isSteady());
        }
    }
}

TEST_P(AgainstDenseReference, ZeroInitialCovarianceMatchesTextbookFilter) {
    // The paper's start: x = 0 known exactly (P0 = 0). The first gain is then only the
    // process noise against the measurement noise, so the first estimate stays near 0.
    const ArrayCase c = GetParam();
    const Recording rec = simulate(c, 3000.0 / c.fsHz, 13);
    FilterOptions options;
    options.initialState = InitialStateMode::Zero;
    options.initialBiasVarianceDps2 = 0.0;
    options.initialRateVarianceDps2 = 0.0;
    options.steadyStateFastPath = false;
    for (double qOmega : {10.0, 1e3, 1e5}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        DirectFilter filter(c.model(), qOmega, options);
        EXPECT_EQ(maxAbs(filter.state()), 0.0);
        const Eigen::VectorXd fast = runFilter(filter, rec.ratesDps);
        DenseKalmanFilter kf = directReference(c, qOmega, options, rec.ratesDps.col(0));
        const Eigen::VectorXd slow = runDirectReference(kf, rec.ratesDps);
        ASSERT_TRUE(fast.allFinite());
        EXPECT_LT(relativeDifference(fast, slow), 1e-9);
        // From x = 0, P = 0 the first prior is P = Q_d, so the first estimate is
        // q 1^T S^-1 y_0 with S = diag(sigma_b^2 T) + q 1 1^T + R_d (q = sigma_omega^2 T).
        const double q = std::pow(sigmaOmegaDpsPerSqrtS(qOmega), 2) * c.periodS();
        const Eigen::VectorXd ones = Eigen::VectorXd::Ones(c.size());
        const Eigen::MatrixXd firstS = Eigen::MatrixXd(c.biasIncrementVariance().asDiagonal()) +
                                       q * ones * ones.transpose() + c.noiseCovariancePerSample();
        const double firstEstimate = q * ones.dot(firstS.llt().solve(rec.ratesDps.col(0)));
        EXPECT_NEAR(fast(0), firstEstimate, 1e-12 * std::max(1.0, std::abs(firstEstimate)));
    }
    DifferencingFilter differencing(c.model(), options);
    const Eigen::VectorXd fast = runFilter(differencing, rec.ratesDps);
    DenseKalmanFilter kf = differencingReference(c, options);
    EXPECT_LT(relativeDifference(fast, runDifferencingReference(kf, rec.ratesDps)), 1e-9);
}

TEST_P(AgainstDenseReference, DirectLikelihoodMatchesTextbookFilter) {
    // The engine sums scalar innovations of decorrelated readings z = T y; the textbook
    // filter sees y itself with its full innovation covariance. They agree once the
    // engine adds ln |det T| per sample.
    const ArrayCase c = GetParam();
    const Recording rec = simulate(c, 3000.0 / c.fsHz, 14);
    for (double qOmega : {10.0, 1e3, 1e6}) {
        for (InitialStateMode mode : {InitialStateMode::Zero, InitialStateMode::FirstSample}) {
            SCOPED_TRACE("q_omega " + std::to_string(qOmega) + ", " + modeName(mode));
            FilterOptions options;
            options.initialState = mode;
            options.steadyStateFastPath = false;
            DirectFilter filter(c.model(), qOmega, options);
            Eigen::VectorXd out(rec.sampleCount());
            filter.processWithLikelihood(rec.ratesDps, out);
            DenseKalmanFilter kf = directReference(c, qOmega, options, rec.ratesDps.col(0));
            const Eigen::VectorXd slow = runDirectReference(kf, rec.ratesDps);
            EXPECT_LT(relativeDifference(out, slow), 1e-9);
            EXPECT_NEAR(filter.logLikelihood(), kf.logLikelihood(),
                        1e-9 * std::abs(kf.logLikelihood()));
        }
    }
}

TEST_P(AgainstDenseReference, DifferencingFilterMatchesTextbookFilter) {
    const ArrayCase c = GetParam();
    const Recording rec = simulate(c, 3000.0 / c.fsHz, 12);
    for (InitialStateMode mode : {InitialStateMode::Zero, InitialStateMode::FirstSample}) {
        SCOPED_TRACE(modeName(mode));
        FilterOptions options;
        options.initialState = mode; // no rate state: both modes start from b = 0
        options.steadyStateFastPath = false;
        options.initialBiasVarianceDps2 = 0.5;
        DifferencingFilter filter(c.model(), options);
        const Eigen::VectorXd fast = runFilter(filter, rec.ratesDps);
        DenseKalmanFilter kf = differencingReference(c, options);
        const Eigen::VectorXd slow = runDifferencingReference(kf, rec.ratesDps);
        EXPECT_LT(relativeDifference(fast, slow), 1e-9);
        EXPECT_LT((filter.biasEstimate() - kf.state()).cwiseAbs().maxCoeff(), 1e-9);
    }
}

std::string caseName(const ::testing::TestParamInfo<ArrayCase>& param) {
    std::string name = param.param.name;
    std::replace_if(
        name.begin(), name.end(),
        [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) == 0; }, '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Arrays, AgainstDenseReference, ::testing::ValuesIn(referenceCases()),
                         caseName);

// ---------------------------------------------------------------- 2. closed form

// Scalar random walk x_k = x_(k-1) + w (var q) seen as z = x + v (var r): the steady prior
// variance solves P^2 - q P - q r = 0 (from P- = P+ + q, P+ = (1 - K) P-, K = P-/(P- + r)).
double steadyScalarGain(double q, double r) {
    const double prior = 0.5 * (q + std::sqrt(q * q + 4.0 * q * r));
    return prior / (prior + r);
}

// N identical gyros without (practically) any bias drift: the differences carry no rate
// and are uncorrelated with the mean, so the direct filter is the scalar filter of the
// common mode c^T b + omega (increment variance sigma_omega^2 T + sigma_b^2 T / N) seen
// through the mean of the gyros (variance sigma_n^2 fs / N). Run on zeros until the gain
// has converged (the state stays exactly 0), then feed data.
struct ClosedFormSetup {
    static constexpr int kGyros = 6;
    static constexpr double kFsHz = 100.0;
    static constexpr double kArw = 6.0;    // sigma_n = 0.1 (deg/s)/sqrt(Hz)
    static constexpr double kRrw = 1e-6;   // tiny but > 0, so the model is valid
    static constexpr double kQOmega = 1e3; // sigma_omega = 0.278 (deg/s)/sqrt(s)
    static constexpr Eigen::Index kSettleSamples = 20000;

    ArrayCase array = identicalCase(kGyros, kFsHz, kArw, kRrw);
    double gain() const {
        const double sigmaOmega = sigmaOmegaDpsPerSqrtS(kQOmega);
        const double sigmaBias = rrwToDpsPerSqrtS(kRrw);
        const double q = (sigmaOmega * sigmaOmega + sigmaBias * sigmaBias / kGyros) / kFsHz;
        const double sigmaNoise = arwToDpsPerSqrtHz(kArw);
        const double r = sigmaNoise * sigmaNoise * kFsHz / kGyros;
        return steadyScalarGain(q, r);
    }
    std::unique_ptr<DirectFilter> settledFilter() const {
        FilterOptions options;
        options.initialState = InitialStateMode::Zero;
        options.steadyStateFastPath = false;
        auto filter = std::make_unique<DirectFilter>(array.model(), kQOmega, options);
        const Eigen::VectorXd out =
            runFilter(*filter, Eigen::MatrixXd::Zero(kGyros, kSettleSamples));
        EXPECT_EQ(maxAbs(out), 0.0);
        return filter;
    }
};

TEST(DirectFilterClosedForm, SettledUnitStepResponseIsFirstOrderWithTheSteadyGain) {
    const ClosedFormSetup setup;
    const double gain = setup.gain();
    // Sanity of the closed form: about sqrt(q/r) for q << r.
    EXPECT_NEAR(gain, 0.0658, 0.001);
    const auto filter = setup.settledFilter();
    constexpr Eigen::Index kSteps = 400;
    const Eigen::VectorXd out =
        runFilter(*filter, Eigen::MatrixXd::Ones(ClosedFormSetup::kGyros, kSteps));
    for (Eigen::Index j = 0; j < kSteps; ++j) {
        const double expected = 1.0 - std::pow(1.0 - gain, static_cast<double>(j + 1));
        ASSERT_NEAR(out(j), expected, 1e-9) << "sample " << j << " after the step";
    }
}

TEST(DirectFilterClosedForm, SettledOutputIsTheScalarRecursionOnTheMeanOfTheGyros) {
    const ClosedFormSetup setup;
    const double gain = setup.gain();
    const auto filter = setup.settledFilter();
    const Recording rec = simulate(setup.array, 30.0, 21);
    const Eigen::VectorXd out = runFilter(*filter, rec.ratesDps);
    Eigen::VectorXd expected(rec.sampleCount());
    double x = 0.0;
    for (Eigen::Index k = 0; k < rec.sampleCount(); ++k) {
        x += gain * (rec.ratesDps.col(k).mean() - x);
        expected(k) = x;
    }
    EXPECT_LT(relativeDifference(out, expected), 1e-9);
}

// ---------------------------------------------------------------- 3. invariants

// The steady-state (modal) path takes over once the gain has converged and must then give
// the time-varying filter's output; before the switch both run the same code.
void expectFastPathMatches(const GyroArrayModel& array, const Recording& rec,
                           const std::optional<double>& qOmega) {
    FilterOptions fastOptions;
    fastOptions.initialState = InitialStateMode::Zero;
    FilterOptions slowOptions = fastOptions;
    slowOptions.steadyStateFastPath = false;
    std::unique_ptr<FusionFilter> fast;
    std::unique_ptr<FusionFilter> slow;
    if (qOmega) {
        fast = std::make_unique<DirectFilter>(array, *qOmega, fastOptions);
        slow = std::make_unique<DirectFilter>(array, *qOmega, slowOptions);
    } else {
        fast = std::make_unique<DifferencingFilter>(array, fastOptions);
        slow = std::make_unique<DifferencingFilter>(array, slowOptions);
    }
    const Eigen::VectorXd a = runFilter(*fast, rec.ratesDps);
    const Eigen::VectorXd b = runFilter(*slow, rec.ratesDps);
    const long long since = fast->steadySinceSample();
    ASSERT_GE(since, 0) << "the gain never converged";
    ASSERT_LT(since, rec.sampleCount());
    EXPECT_TRUE(fast->isSteady());
    EXPECT_FALSE(slow->isSteady());
    EXPECT_EQ(slow->steadySinceSample(), -1);
    const auto switchIndex = static_cast<Eigen::Index>(since);
    EXPECT_TRUE((a.head(switchIndex).array() == b.head(switchIndex).array()).all());
    const Eigen::Index rest = rec.sampleCount() - switchIndex;
    EXPECT_LT(relativeDifference(a.tail(rest), b.tail(rest)), 1e-9);
}

TEST(SteadyStatePath, EqualsTimeVaryingFilterOnThePaperScenarios) {
    for (const char* name : {"table2-constant", "table3-sine"}) {
        const Scenario sc = scenario(name, 3);
        const Recording rec = simulateArray(sc.spec);
        for (double qOmega : sc.paperQOmegaValues) {
            SCOPED_TRACE(std::string(name) + " q_omega " + std::to_string(qOmega));
            expectFastPathMatches(sc.spec.array, rec, qOmega);
        }
        SCOPED_TRACE(std::string(name) + " differencing");
        expectFastPathMatches(sc.spec.array, rec, std::nullopt);
    }
}

TEST(SteadyStatePath, EqualsTimeVaryingFilterOnALongTurntableRun) {
    // The turntable's bias modes are slow (minutes), so the gain needs a long run.
    Scenario sc = scenario("table4-turntable-constant", 4);
    sc.spec.durationS = 1800.0;
    const Recording rec = simulateArray(sc.spec);
    for (double qOmega : {1e3, 1e8}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        expectFastPathMatches(sc.spec.array, rec, qOmega);
    }
}

// Different, correlated gyros with fast bias modes (large RRW), so the gain converges in
// about a minute.
ArrayCase mixedArray() {
    return ArrayCase{"mixed", {3.0, 6.0, 9.0, 12.0}, {3000.0, 6000.0, 9000.0, 20000.0}, 0.3, 100.0};
}

TEST(SteadyStatePath, LikelihoodEqualsTheTimeVaryingFilters) {
    // In the steady state the innovation covariance is constant and the innovation comes
    // from the modal state; the sum must continue the time-varying filter's.
    const ArrayCase c = mixedArray();
    const Recording rec = simulate(c, 1000.0, 6);
    for (double qOmega : {1e2, 1e4, 1e8}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        FilterOptions options;
        DirectFilter fast(c.model(), qOmega, options);
        options.steadyStateFastPath = false;
        DirectFilter slow(c.model(), qOmega, options);
        Eigen::VectorXd out(rec.sampleCount());
        fast.processWithLikelihood(rec.ratesDps, out);
        slow.processWithLikelihood(rec.ratesDps, out);
        ASSERT_TRUE(fast.isSteady());
        ASSERT_LT(fast.steadySinceSample(), rec.sampleCount() / 2);
        EXPECT_NEAR(fast.logLikelihood(), slow.logLikelihood(),
                    1e-9 * std::abs(slow.logLikelihood()));
        // Without the likelihood the sum stays where it was; a reset clears it.
        const double before = fast.logLikelihood();
        runFilter(fast, rec.ratesDps.leftCols(100));
        EXPECT_EQ(fast.logLikelihood(), before);
        fast.reset();
        EXPECT_EQ(fast.logLikelihood(), 0.0);
    }
}

TEST(SteadyStatePath, DifferentGyrosDeviateOnlyAlongTheUnobservableMode) {
    // What the data can see, the gyro-level states b_i + omega, must agree to rounding; the
    // deviation d = x_fast - x_slow must lie along v = [1 .. 1, -1].
    const ArrayCase c = mixedArray();
    const Recording rec = simulate(c, 1000.0, 5);
    const Eigen::Index block = 1000;
    for (double qOmega : {1e4, 1e8}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        FilterOptions options;
        options.initialState = InitialStateMode::Zero;
        DirectFilter fast(c.model(), qOmega, options);
        options.steadyStateFastPath = false;
        DirectFilter slow(c.model(), qOmega, options);
        double largestObservable = 0.0;
        double largestAlongV = 0.0;
        for (Eigen::Index k = 0; k + block <= rec.sampleCount(); k += block) {
            runFilter(fast, rec.ratesDps.middleCols(k, block));
            runFilter(slow, rec.ratesDps.middleCols(k, block));
            const Eigen::VectorXd d = fast.state() - slow.state();
            const Eigen::VectorXd observable = d.head(c.size()).array() + d(c.size());
            largestObservable = std::max(largestObservable, maxAbs(observable));
            largestAlongV = std::max(largestAlongV, std::abs(d(c.size())));
        }
        ASSERT_TRUE(fast.isSteady());
        EXPECT_LT(largestObservable, 1e-11);
        EXPECT_LT(largestAlongV, 1e-6);
    }
}

TEST(SteadyStatePath, EqualsTimeVaryingFilterForDifferentGyrosOverALongRun) {
    // Slow bias modes: a switch while |K - K_inf| is still ~1e-9 lets innovations leak into
    // the unobservable mode and omega random-walks away from the exact filter (~1e-7 deg/s
    // after 1000 s, without bound); the switch must wait until the gain has truly converged.
    const ArrayCase c = mixedArray();
    const Recording rec = simulate(c, 1000.0, 5);
    for (double qOmega : {1e2, 1e4, 1e8}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        expectFastPathMatches(c.model(), rec, qOmega);
    }
    SCOPED_TRACE("differencing");
    expectFastPathMatches(c.model(), rec, std::nullopt);
}

TEST(DirectFilter, EqualsDifferencingFilterAtVeryLargeQOmega) {
    // With omega free the direct model keeps no memory of it: the biases are estimated from
    // the differences alone, as in model 2, and for identical gyros the rate is their mean.
    const Scenario sc = scenario("table4-turntable-constant", 6);
    const Recording rec = simulateArray(sc.spec);
    for (bool fastPath : {false, true}) {
        FilterOptions options;
        options.steadyStateFastPath = fastPath;
        DifferencingFilter differencing(sc.spec.array, options);
        const Eigen::VectorXd reference = runFilter(differencing, rec.ratesDps);
        for (double qOmega : {1e10, 1e11, 1e12}) {
            SCOPED_TRACE("q_omega " + std::to_string(qOmega) + (fastPath ? " fast" : " slow"));
            DirectFilter direct(sc.spec.array, qOmega, options);
            const Eigen::VectorXd out = runFilter(direct, rec.ratesDps);
            EXPECT_LT((out - reference).cwiseAbs().maxCoeff(), 1e-9);
        }
    }
}

TEST(DirectFilter, AtVeryLargeQOmegaIsTheWeightedMeanOfTheDifferencingResiduals) {
    // Gyros of different ARW: the direct model then weighs y - b_hat by R^-1 1 (the best
    // linear unbiased mean), while model 2 takes the plain mean (paper eq. 19).
    const ArrayCase c{"three different", {3.0, 6.0, 12.0}, {100.0, 600.0, 2000.0}, 0.0, 100.0};
    const Recording rec = simulate(c, 30.0, 7);
    FilterOptions options;
    options.steadyStateFastPath = false;
    DenseKalmanFilter kf = differencingReference(c, options);
    Eigen::MatrixXd biasHistory;
    const Eigen::VectorXd plainMean = runDifferencingReference(kf, rec.ratesDps, &biasHistory);
    const Eigen::MatrixXd rInverse = c.noiseCovariancePerSample().inverse();
    const Eigen::VectorXd weights = rInverse * Eigen::VectorXd::Ones(c.size()) / rInverse.sum();
    const Eigen::VectorXd weightedMean =
        ((rec.ratesDps - biasHistory).transpose() * weights).eval();
    DirectFilter direct(c.model(), 1e12, options);
    const Eigen::VectorXd out = runFilter(direct, rec.ratesDps);
    EXPECT_LT((out - weightedMean).cwiseAbs().maxCoeff(), 1e-9);
    // ... and visibly not model 2's plain mean.
    EXPECT_GT((out - plainMean).cwiseAbs().maxCoeff(), 0.1);
}

TEST(DirectFilter, StaysFiniteAndSensibleForEveryDecadeOfQOmegaOverAnHour) {
    // One hour at 200 Hz (720,000 samples) of the turntable array at a constant 40 deg/s
    // (its turn-on biases have zero mean).
    Scenario sc = scenario("table4-turntable-constant", 8);
    sc.spec.durationS = 3600.0;
    const Recording rec = simulateArray(sc.spec);
    ASSERT_EQ(rec.sampleCount(), 720000);
    FilterOptions options; // fast path on
    options.initialState = InitialStateMode::Zero;
    DifferencingFilter differencing(sc.spec.array, options);
    const Eigen::VectorXd differencingOut = runFilter(differencing, rec.ratesDps);
    const Eigen::Index lastTenMinutes = 120000;
    for (int decade = -3; decade <= 12; ++decade) {
        const double qOmega = std::pow(10.0, decade);
        SCOPED_TRACE("q_omega 1e" + std::to_string(decade));
        DirectFilter filter(sc.spec.array, qOmega, options);
        const Eigen::VectorXd out = runFilter(filter, rec.ratesDps);
        ASSERT_TRUE(out.allFinite());
        ASSERT_TRUE(filter.state().allFinite());
        // Never further from the true rate than a few sigma of one gyro (1.46 deg/s).
        EXPECT_LT((out.array() - 40.0).abs().maxCoeff(), 7.0);
        EXPECT_TRUE(filter.isSteady());
        if (decade == 12) {
            EXPECT_LT((out - differencingOut).cwiseAbs().maxCoeff(), 1e-6);
        }
        if (decade == -3) {
            // The DC gain of the converged filter is ~2e-6 here (sigma_omega^2 << s_b^2),
            // but it only applies to changes after convergence: the level seen at the start
            // is split by P0 (rate : mean bias = rateVar : biasVar / N) and then sits in the
            // unobservable mode, which the data never move. So the output stays at that
            // fraction of the early level, and hardly moves.
            const double p0MeanBias = options.initialBiasVarianceDps2 / 6.0;
            const double split =
                options.initialRateVarianceDps2 / (options.initialRateVarianceDps2 + p0MeanBias);
            EXPECT_NEAR(out.tail(lastTenMinutes).mean(), split * 40.0, 0.03);
            EXPECT_LT(stddev(out.tail(lastTenMinutes)), 1e-3);
        }
    }
    // From the first sample, only that sample's error is split: the output stays at the
    // level, 40 deg/s.
    FilterOptions firstSample = options;
    firstSample.initialState = InitialStateMode::FirstSample;
    DirectFilter filter(sc.spec.array, 1e-3, firstSample);
    const Eigen::VectorXd out = runFilter(filter, rec.ratesDps);
    EXPECT_NEAR(out.tail(lastTenMinutes).mean(), 40.0, 0.03);
}

TEST(DifferencingFilter, IsThePlainMeanWhenAllRrwAreEqual) {
    // Different and correlated ARW, equal RRW: the mean bias never moves (docs/model.md).
    const std::vector<ArrayCase> cases = {
        ArrayCase{"correlated", {3.0, 6.0, 9.0, 12.0}, {800.0, 800.0, 800.0, 800.0}, 0.3, 100.0},
        ArrayCase{"negatively correlated", {5.0, 5.0, 7.0}, {300.0, 300.0, 300.0}, -0.4, 200.0},
        identicalCase(6, 200.0, 6.2, 100.0),
    };
    for (const ArrayCase& c : cases) {
        const Recording rec = simulate(c, 60.0, 9);
        const Eigen::VectorXd plainMean = rec.ratesDps.colwise().mean().transpose();
        EXPECT_TRUE(differencingEqualsPlainMean(c.model()));
        for (bool fastPath : {false, true}) {
            SCOPED_TRACE(c.name + (fastPath ? " fast" : " slow"));
            FilterOptions options;
            options.steadyStateFastPath = fastPath;
            DifferencingFilter filter(c.model(), options);
            const Eigen::VectorXd out = runFilter(filter, rec.ratesDps);
            EXPECT_LT((out - plainMean).cwiseAbs().maxCoeff(), 1e-12 * maxAbs(plainMean));
        }
    }
}

TEST(DifferencingFilter, IsNotThePlainMeanWhenRrwDiffer) {
    const ArrayCase c{
        "different RRW", {6.0, 6.0, 6.0, 6.0}, {100.0, 500.0, 2000.0, 8000.0}, 0.0, 100.0};
    EXPECT_FALSE(differencingEqualsPlainMean(c.model()));
    const Recording rec = simulate(c, 60.0, 10);
    const Eigen::VectorXd plainMean = rec.ratesDps.colwise().mean().transpose();
    DifferencingFilter filter(c.model());
    const Eigen::VectorXd out = runFilter(filter, rec.ratesDps);
    EXPECT_GT((out - plainMean).cwiseAbs().maxCoeff(), 0.01);
}

// ---------------------------------------------------------------- streaming and state

Eigen::VectorXd runInRandomBlocks(FusionFilter& filter, const Eigen::MatrixXd& rates,
                                  std::uint32_t seed) {
    std::mt19937 engine(seed);
    std::uniform_int_distribution<int> blockSize(0, 700);
    Eigen::VectorXd out(rates.cols());
    Eigen::Index next = 0;
    while (next < rates.cols()) {
        const Eigen::Index size = std::min<Eigen::Index>(blockSize(engine), rates.cols() - next);
        Eigen::VectorXd part(size);
        filter.process(rates.middleCols(next, size), part);
        out.segment(next, size) = part;
        next += size;
    }
    return out;
}

bool bitIdentical(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() && (a.array() == b.array()).all();
}

TEST(Streaming, RandomBlockSizesGiveBitIdenticalOutput) {
    // table3 converges mid-run, so blocks straddle the switch to the steady-state form.
    const Scenario sc = scenario("table3-sine", 12);
    const Recording rec = simulateArray(sc.spec);
    std::uint32_t seed = 1;
    for (bool fastPath : {false, true}) {
        for (InitialStateMode mode : {InitialStateMode::Zero, InitialStateMode::FirstSample}) {
            SCOPED_TRACE(std::string(modeName(mode)) + (fastPath ? " fast" : " slow"));
            FilterOptions options;
            options.initialState = mode;
            options.steadyStateFastPath = fastPath;
            DirectFilter whole(sc.spec.array, 1e3, options);
            DirectFilter blocks(sc.spec.array, 1e3, options);
            const Eigen::VectorXd a = runFilter(whole, rec.ratesDps);
            const Eigen::VectorXd b = runInRandomBlocks(blocks, rec.ratesDps, seed++);
            EXPECT_TRUE(bitIdentical(a, b));
            EXPECT_EQ(blocks.sampleCount(), rec.sampleCount());
            EXPECT_EQ(blocks.steadySinceSample(), whole.steadySinceSample());
            if (fastPath) {
                EXPECT_GE(whole.steadySinceSample(), 0);
            }

            DifferencingFilter wholeDifferencing(sc.spec.array, options);
            DifferencingFilter blockDifferencing(sc.spec.array, options);
            EXPECT_TRUE(bitIdentical(runFilter(wholeDifferencing, rec.ratesDps),
                                     runInRandomBlocks(blockDifferencing, rec.ratesDps, seed++)));
        }
    }
}

TEST(SetQOmega, TakesEffectFromTheNextSampleLikeAStitchedReference) {
    const ArrayCase c{"three different", {3.0, 6.0, 12.0}, {100.0, 600.0, 2000.0}, 0.0, 100.0};
    const Recording rec = simulate(c, 40.0, 13);
    const Eigen::Index switchAt = 1500;
    const Eigen::Index rest = rec.sampleCount() - switchAt;
    FilterOptions options;
    options.steadyStateFastPath = false;
    DirectFilter unchanged(c.model(), 1e3, options);
    const Eigen::VectorXd a = runFilter(unchanged, rec.ratesDps);
    DirectFilter changed(c.model(), 1e3, options);
    const Eigen::VectorXd before = runFilter(changed, rec.ratesDps.leftCols(switchAt));
    changed.setQOmega(1e5);
    EXPECT_EQ(changed.qOmega(), 1e5);
    const Eigen::VectorXd after = runFilter(changed, rec.ratesDps.rightCols(rest));
    EXPECT_TRUE(bitIdentical(before, a.head(switchAt)));
    EXPECT_NE(after(0), a(switchAt));

    // The reference: one textbook filter whose rate increment variance changes at switchAt.
    DenseKalmanFilter kf = directReference(c, 1e3, options, rec.ratesDps.col(0));
    Eigen::VectorXd expected(rec.sampleCount());
    for (Eigen::Index k = 0; k < rec.sampleCount(); ++k) {
        if (k == switchAt) {
            const double sigmaOmega = sigmaOmegaDpsPerSqrtS(1e5);
            kf.setProcessVariance(c.size(), sigmaOmega * sigmaOmega * c.periodS());
        }
        kf.step(rec.ratesDps.col(k));
        expected(k) = kf.state()(c.size());
    }
    Eigen::VectorXd out(rec.sampleCount());
    out << before, after;
    EXPECT_LT(relativeDifference(out, expected), 1e-9);
}

TEST(SetQOmega, LeavesTheSteadyStateFormAndMatchesTheTimeVaryingFilter) {
    const Scenario sc = scenario("table2-constant", 14);
    const Recording rec = simulateArray(sc.spec);
    const Eigen::Index switchAt = 3000; // the gain has converged by sample 1000
    const Eigen::Index rest = rec.sampleCount() - switchAt;
    const auto runSwitched = [&](bool fastPath, bool& wasSteady, bool& steadyAfterSwitch) {
        FilterOptions options;
        options.steadyStateFastPath = fastPath;
        DirectFilter filter(sc.spec.array, 1e2, options);
        Eigen::VectorXd out(rec.sampleCount());
        out.head(switchAt) = runFilter(filter, rec.ratesDps.leftCols(switchAt));
        wasSteady = filter.isSteady();
        filter.setQOmega(1e4);
        steadyAfterSwitch = filter.isSteady();
        out.tail(rest) = runFilter(filter, rec.ratesDps.rightCols(rest));
        return out;
    };
    bool fastWasSteady = false;
    bool fastSteadyAfterSwitch = true;
    bool slowWasSteady = true;
    bool slowSteadyAfterSwitch = true;
    const Eigen::VectorXd fast = runSwitched(true, fastWasSteady, fastSteadyAfterSwitch);
    const Eigen::VectorXd slow = runSwitched(false, slowWasSteady, slowSteadyAfterSwitch);
    EXPECT_TRUE(fastWasSteady);
    EXPECT_FALSE(fastSteadyAfterSwitch);
    EXPECT_FALSE(slowWasSteady);
    EXPECT_LT(relativeDifference(fast, slow), 1e-9);
}

TEST(Reset, GivesTheOutputOfAFreshFilter) {
    const Scenario sc = scenario("table2-constant", 15);
    const Recording rec = simulateArray(sc.spec);
    for (InitialStateMode mode : {InitialStateMode::Zero, InitialStateMode::FirstSample}) {
        SCOPED_TRACE(modeName(mode));
        FilterOptions options;
        options.initialState = mode;
        DirectFilter fresh(sc.spec.array, 1e3, options);
        const Eigen::VectorXd expected = runFilter(fresh, rec.ratesDps);
        DirectFilter reused(sc.spec.array, 1e3, options);
        runFilter(reused, rec.ratesDps.rightCols(4000)); // other data, reaches steady state
        ASSERT_TRUE(reused.isSteady());
        reused.reset();
        EXPECT_EQ(reused.sampleCount(), 0);
        EXPECT_FALSE(reused.isSteady());
        EXPECT_EQ(reused.steadySinceSample(), -1);
        EXPECT_TRUE(bitIdentical(runFilter(reused, rec.ratesDps), expected));

        // After a change of q_omega, reset keeps the new q_omega.
        DirectFilter retuned(sc.spec.array, 10.0, options);
        runFilter(retuned, rec.ratesDps.leftCols(2000));
        retuned.setQOmega(1e3);
        retuned.reset();
        EXPECT_TRUE(bitIdentical(runFilter(retuned, rec.ratesDps), expected));

        DifferencingFilter freshDifferencing(sc.spec.array, options);
        const Eigen::VectorXd expectedDifferencing = runFilter(freshDifferencing, rec.ratesDps);
        DifferencingFilter reusedDifferencing(sc.spec.array, options);
        runFilter(reusedDifferencing, rec.ratesDps.rightCols(4000));
        reusedDifferencing.reset();
        EXPECT_EQ(reusedDifferencing.sampleCount(), 0);
        EXPECT_TRUE(
            bitIdentical(runFilter(reusedDifferencing, rec.ratesDps), expectedDifferencing));
    }
}

TEST(InvalidInput, Throws) {
    const GyroArrayModel array = identicalCase(4, 100.0, 6.0, 300.0).model();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double q : {0.0, -1.0, nan, inf, -inf}) {
        EXPECT_THROW(DirectFilter(array, q), std::invalid_argument) << q;
        EXPECT_THROW(validateQOmega(q), std::invalid_argument) << q;
        EXPECT_THROW(directModel(array, q, FilterOptions{}), std::invalid_argument) << q;
        DirectFilter filter(array, 1e3);
        EXPECT_THROW(filter.setQOmega(q), std::invalid_argument) << q;
        EXPECT_EQ(filter.qOmega(), 1e3);
    }
    for (double variance : {-1.0, nan, inf}) { // 0 is the paper's start and allowed
        FilterOptions badBias;
        badBias.initialBiasVarianceDps2 = variance;
        FilterOptions badRate;
        badRate.initialRateVarianceDps2 = variance;
        EXPECT_THROW(validate(badBias), std::invalid_argument) << variance;
        EXPECT_THROW(validate(badRate), std::invalid_argument) << variance;
        EXPECT_THROW(DirectFilter(array, 1e3, badBias), std::invalid_argument) << variance;
        EXPECT_THROW(DirectFilter(array, 1e3, badRate), std::invalid_argument) << variance;
        EXPECT_THROW(DifferencingFilter(array, badBias), std::invalid_argument) << variance;
        EXPECT_THROW(differencingModel(array, badBias), std::invalid_argument) << variance;
    }
    DirectFilter direct(array, 1e3);
    DifferencingFilter differencing(array);
    for (FusionFilter* filter :
         {static_cast<FusionFilter*>(&direct), static_cast<FusionFilter*>(&differencing)}) {
        Eigen::VectorXd out(10);
        EXPECT_THROW(filter->process(Eigen::MatrixXd::Zero(3, 10), out), std::invalid_argument);
        EXPECT_THROW(filter->process(Eigen::MatrixXd::Zero(5, 10), out), std::invalid_argument);
        Eigen::VectorXd shortOut(9);
        EXPECT_THROW(filter->process(Eigen::MatrixXd::Zero(4, 10), shortOut),
                     std::invalid_argument);
        EXPECT_EQ(filter->sampleCount(), 0);
        EXPECT_NO_THROW(filter->process(Eigen::MatrixXd::Zero(4, 10), out));
        EXPECT_EQ(filter->sampleCount(), 10);
        EXPECT_EQ(filter->gyroCount(), 4);
    }
}

// ---------------------------------------------------------------- 4. the paper's scenarios

TEST(PaperScenarios, Table2SmallQOmegaAttenuatesByTheDcGain) {
    // docs/model.md: DC gain = sigma_omega^2 / (sigma_omega^2 + s_b^2), s_b^2 = sigma_b^2 / N.
    const Scenario sc = scenario("table2-constant", 16);
    const Recording rec = simulateArray(sc.spec);
    const double sigmaBias = rrwToDpsPerSqrtS(600.0);
    const double sb2 = sigmaBias * sigmaBias / 6.0;
    const double sigmaOmega = sigmaOmegaDpsPerSqrtS(10.0);
    const double dcGain = sigmaOmega * sigmaOmega / (sigmaOmega * sigmaOmega + sb2);
    EXPECT_NEAR(dcGain, 6.0 / 7.0, 1e-12);
    // Started with P0 proportional to Q_d the common level is split between the rate and the
    // mean bias in the DC-gain ratio from the first sample on (the paper's "from zero").
    const auto meanWithProportionalP0 = [&](double qOmega) {
        const double sigma = sigmaOmegaDpsPerSqrtS(qOmega);
        FilterOptions options;
        options.initialState = InitialStateMode::Zero;
        options.initialBiasVarianceDps2 = sigmaBias * sigmaBias / sc.spec.array.fsHz();
        options.initialRateVarianceDps2 = sigma * sigma / sc.spec.array.fsHz();
        DirectFilter filter(sc.spec.array, qOmega, options);
        return mean(runFilter(filter, rec.ratesDps));
    };
    const double ratio = meanWithProportionalP0(10.0) / meanWithProportionalP0(1e8);
    EXPECT_NEAR(ratio, dcGain, 0.02 * dcGain);

    // With the default P0 (rate 100, biases 1 (deg/s)^2) the first samples' level goes to
    // the rate in the ratio 100 : 1/6 and stays there: hardly any attenuation.
    const auto meanWithDefaultP0 = [&](double qOmega) {
        FilterOptions options;
        options.initialState = InitialStateMode::Zero;
        DirectFilter filter(sc.spec.array, qOmega, options);
        return mean(runFilter(filter, rec.ratesDps));
    };
    const double defaultRatio = meanWithDefaultP0(10.0) / meanWithDefaultP0(1e8);
    EXPECT_NEAR(defaultRatio, 100.0 / (100.0 + 1.0 / 6.0), 3e-4);
}

TEST(PaperScenarios, Table4DirectReducesNoiseFarMoreThanDifferencing) {
    const Scenario sc = scenario("table4-turntable-constant", 17);
    const Recording rec = simulateArray(sc.spec);
    const Eigen::VectorXd truth = *rec.referenceDps;
    const Eigen::Index skip = 200; // the first second: start-up transient
    const Eigen::Index n = rec.sampleCount() - skip;
    const auto errorStd = [&](const Eigen::VectorXd& estimate) {
        return stddev((estimate - truth).tail(n));
    };
    const double individual = errorStd(rec.ratesDps.row(0).transpose());
    DifferencingFilter differencing(sc.spec.array);
    const double differencingStd = errorStd(runFilter(differencing, rec.ratesDps));
    EXPECT_NEAR(individual / differencingStd, std::sqrt(6.0), 0.05 * std::sqrt(6.0));
    for (double qOmega : {1e2, 1e3}) {
        DirectFilter direct(sc.spec.array, qOmega);
        const double directStd = errorStd(runFilter(direct, rec.ratesDps));
        EXPECT_LT(directStd, differencingStd / 5.0) << "q_omega " << qOmega;
    }
}

} // namespace
} // namespace vgyro
