// Tests of the frequency responses (paper eqs. 20-22): DC gain theory, the continuous
// steady-state direct filter in closed form, the discrete filter against a textbook Riccati
// recursion and a complex solve written here, bandwidths, the flat differencing response,
// the doubling steady state against the sample-by-sample recursion, and the Bode helpers.

#include "core/analysis/frequency_response.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/filters/filter_options.hpp"
#include "core/filters/kalman_engine.hpp"
#include "core/filters/modal_decomposition.hpp"
#include "core/filters/steady_state.hpp"
#include "core/model/gyro_array.hpp"
#include "tests/core/array_spec.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

namespace vgyro {
namespace {

constexpr double kPi = std::numbers::pi;
// |H| at the -3 dB point relative to |H(0)|: the half-power point 1/sqrt(2) (-3.0103 dB),
// which a first-order low-pass 1/(1 + j f/fc) reaches exactly at its corner f = fc.
const double kHalfPower = 1.0 / std::sqrt(2.0);

using test::ArraySpec;
using test::arwToDpsPerSqrtHz;
using test::rrwToDpsPerSqrtS;
using test::sigmaOmegaDpsPerSqrtS;

ArraySpec identicalSpec(int n, double fsHz, double arw, double rrw) {
    return ArraySpec{std::vector<double>(static_cast<std::size_t>(n), arw),
                     std::vector<double>(static_cast<std::size_t>(n), rrw), 0.0, fsHz};
}

// Different, correlated gyros with fast bias modes, so the Riccati recursion converges in a
// few thousand samples. s_b^2 = 1.5e-3 (deg/s)^2/s: DC gains from 0.005 (q 10) to 1.
ArraySpec fastMixedSpec() {
    return ArraySpec{{4.0, 6.0, 8.0, 10.0}, {1e4, 2e4, 3e4, 4e4}, 0.2, 100.0};
}

// docs/model.md: sigma_omega^2 / (sigma_omega^2 + s_b^2), 1/s_b^2 = sum 1/sigma_bi^2.
double dcGainByHand(const ArraySpec& spec, double qOmega) {
    const double sigmaOmega = sigmaOmegaDpsPerSqrtS(qOmega);
    const double sb2 = 1.0 / spec.rrwDps().array().square().inverse().sum();
    return sigmaOmega * sigmaOmega / (sigmaOmega * sigmaOmega + sb2);
}

// The converged gain of the textbook discrete filter of model 1 (X = [b; omega],
// H = [I | 1], F = I, Q_d = diag(sigma_b^2, sigma_omega^2) T, R_d), by iterating the Riccati
// recursion P = P + Q; K = P H^T (H P H^T + R)^-1; Joseph update, until K stops changing.
Eigen::MatrixXd textbookSteadyGain(const ArraySpec& spec, double qOmega) {
    const Eigen::Index n = spec.size();
    Eigen::MatrixXd h(n, n + 1);
    h << Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Ones(n);
    const Eigen::MatrixXd r = spec.noiseCovariancePerSample();
    Eigen::VectorXd q(n + 1);
    const double sigmaOmega = sigmaOmegaDpsPerSqrtS(qOmega);
    q << spec.rrwDps().array().square().matrix() / spec.fsHz, sigmaOmega * sigmaOmega / spec.fsHz;
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(n + 1, n + 1);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 1, n);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n + 1, n + 1);
    // The slowest mode of these arrays decays in ~150 samples: 20000 are far more than enough.
    double change = 0.0;
    for (int iteration = 0; iteration < 20000; ++iteration) {
        p.diagonal() += q;
        const Eigen::MatrixXd s = h * p * h.transpose() + r;
        const Eigen::MatrixXd next = s.llt().solve(h * p).transpose();
        const Eigen::MatrixXd a = identity - next * h;
        p = a * p * a.transpose() + next * r * next.transpose();
        change = (next - k).cwiseAbs().maxCoeff();
        k = next;
    }
    EXPECT_LT(change, 1e-13 * k.cwiseAbs().maxCoeff()) << "the Riccati recursion has not converged";
    return k;
}

// H(z) = e^T (I - A z^-1)^-1 K 1, A = I - K H, z = exp(j 2 pi f T): the rate estimate
// x_k = A x_(k-1) + K y_k for a rate common to all gyros.
std::complex<double> textbookDiscreteResponse(const Eigen::MatrixXd& k, double fsHz,
                                              double frequencyHz) {
    const Eigen::Index n = k.cols();
    Eigen::MatrixXd h(n, n + 1);
    h << Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Ones(n);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n + 1, n + 1) - k * h;
    const std::complex<double> zInverse = std::polar(1.0, -2.0 * kPi * frequencyHz / fsHz);
    const Eigen::MatrixXcd system =
        Eigen::MatrixXcd::Identity(n + 1, n + 1) - a.cast<std::complex<double>>() * zInverse;
    const Eigen::VectorXcd rhs = (k * Eigen::VectorXd::Ones(n)).cast<std::complex<double>>();
    const Eigen::VectorXcd x = system.partialPivLu().solve(rhs);
    return x(n);
}

// The DC gain of the discrete filter itself: settle on zeros (the state stays 0 while the
// gain converges), then a noiseless unit rate on every gyro until the output settles.
double simulatedDiscreteDcGain(const ArraySpec& spec, double qOmega) {
    FilterOptions options;
    options.initialState = InitialStateMode::Zero;
    options.steadyStateFastPath = false;
    DirectFilter filter(spec.model(), qOmega, options);
    const Eigen::Index settle = 20000;
    Eigen::VectorXd out(settle);
    filter.process(Eigen::MatrixXd::Zero(spec.size(), settle), out);
    EXPECT_EQ(out.cwiseAbs().maxCoeff(), 0.0);
    filter.process(Eigen::MatrixXd::Ones(spec.size(), settle), out);
    // Settled: the last samples no longer move.
    EXPECT_LT(std::abs(out(settle - 1) - out(settle - 1001)), 1e-13);
    return out(settle - 1);
}

// ---------------------------------------------------------------- DC gain

TEST(DcGain, TheoryMatchesTheHandFormula) {
    const std::vector<ArraySpec> specs = {identicalSpec(6, 100.0, 0.0833, 600.0), fastMixedSpec(),
                                          ArraySpec{{1.0, 2.0, 3.0}, {100.0, 300.0, 900.0}}};
    for (const ArraySpec& spec : specs) {
        for (double qOmega : {1.0, 10.0, 100.0, 1e3, 1e6}) {
            EXPECT_NEAR(directDcGainTheory(spec.model(), qOmega), dcGainByHand(spec, qOmega), 1e-14)
                << "q_omega " << qOmega;
        }
    }
    // The paper's Table 2: q_omega = 10 gives 6/7, q_omega = 100 gives 0.9983.
    const GyroArrayModel table2 = GyroArrayModel::identical(6, 100.0, 0.0833, 600.0);
    EXPECT_NEAR(directDcGainTheory(table2, 10.0), 6.0 / 7.0, 1e-12);
    EXPECT_NEAR(directDcGainTheory(table2, 100.0), 0.9983, 1e-4);
    // A gyro without drift pins the mean bias: nothing is shared with it.
    const ArraySpec noDrift{{6.0, 6.0, 6.0}, {0.0, 600.0, 600.0}};
    EXPECT_EQ(directDcGainTheory(noDrift.model(), 1.0), 1.0);
}

TEST(DcGain, ContinuousResponseAtZeroIsTheTheory) {
    for (const ArraySpec& spec : {identicalSpec(6, 100.0, 0.0833, 600.0), fastMixedSpec(),
                                  ArraySpec{{1.0, 2.0, 3.0}, {100.0, 300.0, 900.0}, -0.3, 200.0}}) {
        for (double qOmega : {1.0, 10.0, 100.0, 1e3, 1e6}) {
            const ContinuousDirectResponse response(spec.model(), qOmega);
            const std::complex<double> h0 = response.at(0.0);
            EXPECT_NEAR(std::abs(h0), dcGainByHand(spec, qOmega), 1e-9) << "q_omega " << qOmega;
            EXPECT_NEAR(h0.imag(), 0.0, 1e-15);
        }
    }
}

TEST(DcGain, DiscreteResponseAtZeroIsTheDiscreteFilterDcGain) {
    const ArraySpec spec = fastMixedSpec();
    for (double qOmega : {10.0, 100.0, 1e3, 1e4}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        const DiscreteResponse response = discreteDirectResponse(spec.model(), qOmega);
        const double simulated = simulatedDiscreteDcGain(spec, qOmega);
        EXPECT_NEAR(response.at(0.0).real(), simulated, 1e-9);
        EXPECT_NEAR(response.at(0.0).imag(), 0.0, 1e-12);
        // The static split of a slow common change (docs/model.md) holds for the discrete
        // filter as well.
        EXPECT_NEAR(simulated, dcGainByHand(spec, qOmega), 1e-9);
    }
}

// ---------------------------------------------------------------- continuous response

// N identical gyros: R = sigma_n^2 I and Q_c = sigma_b^2 I + sigma_omega^2 1 1^T share the
// eigenvector 1, which alone carries the rate: H(s) = g mu / (s + mu) with
// mu = sqrt(sigma_b^2 + N sigma_omega^2) / sigma_n and g = N sigma_omega^2 / (sigma_b^2 +
// N sigma_omega^2); the N-1 difference modes (poles sigma_b / sigma_n) have no residue.
struct IdenticalClosedForm {
    double poleRadPerS;
    double dcGain;

    IdenticalClosedForm(int n, double arwDegPerSqrtHour, double rrw, double qOmega) {
        const double sigmaN = arwToDpsPerSqrtHz(arwDegPerSqrtHour);
        const double sigmaB = rrwToDpsPerSqrtS(rrw);
        const double sigmaOmega = sigmaOmegaDpsPerSqrtS(qOmega);
        const double common = sigmaB * sigmaB + n * sigmaOmega * sigmaOmega;
        poleRadPerS = std::sqrt(common) / sigmaN;
        dcGain = n * sigmaOmega * sigmaOmega / common;
    }
    std::complex<double> at(double frequencyHz) const {
        return dcGain * poleRadPerS /
               (std::complex<double>(0.0, 2.0 * kPi * frequencyHz) + poleRadPerS);
    }
};

TEST(ContinuousResponse, IdenticalGyrosAreFirstOrder) {
    for (double qOmega : {10.0, 1e3, 1e5}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        const IdenticalClosedForm expected(6, 6.0, 600.0, qOmega);
        const ContinuousDirectResponse response(GyroArrayModel::identical(6, 200.0, 6.0, 600.0),
                                                qOmega);
        // The N-1 difference modes are not excited by a common rate (zero residue), so only
        // the common-mode pole remains.
        const Eigen::VectorXd poles = response.polesRadPerS();
        ASSERT_EQ(poles.size(), 1);
        EXPECT_NEAR(poles(0), expected.poleRadPerS, 1e-9 * expected.poleRadPerS);
        for (double f : {0.0, 1e-3, 0.1, 1.0, 10.0, 1e3}) {
            EXPECT_LT(std::abs(response.at(f) - expected.at(f)), 1e-9 * expected.dcGain)
                << f << " Hz";
        }
        const std::optional<double> bandwidth = bandwidthHz(response);
        ASSERT_TRUE(bandwidth.has_value());
        // docs/model.md: f = k / (2 pi), k = sqrt((N q_w + q_b) / r).
        const double expectedBandwidth = expected.poleRadPerS / (2.0 * kPi);
        EXPECT_NEAR(*bandwidth, expectedBandwidth, 1e-9 * expectedBandwidth);
    }
}

TEST(Bandwidth, IncreasesWithQOmega) {
    const GyroArrayModel array = GyroArrayModel::identical(6, 200.0, 6.0, 100.0);
    double previous = 0.0;
    for (double qOmega = 1e2; qOmega <= 1e8 * 1.001; qOmega *= std::sqrt(10.0)) {
        const std::optional<double> bandwidth =
            bandwidthHz(ContinuousDirectResponse(array, qOmega));
        ASSERT_TRUE(bandwidth.has_value()) << qOmega;
        EXPECT_GT(*bandwidth, previous) << qOmega;
        previous = *bandwidth;
    }
    // The discrete filter too, as long as its bandwidth is below Nyquist (100 Hz).
    previous = 0.0;
    for (double qOmega : {1e2, 1e3, 1e4}) {
        const std::optional<double> bandwidth = bandwidthHz(discreteDirectResponse(array, qOmega));
        ASSERT_TRUE(bandwidth.has_value()) << qOmega;
        EXPECT_GT(*bandwidth, previous) << qOmega;
        previous = *bandwidth;
    }
}

TEST(Bandwidth, ApproachesTheCommonModeAsymptoteAndThePaperFit) {
    // sigma_n = 0.1 (deg/s)/sqrt(Hz) (6 deg/sqrt(h)), N = 6. For large sigma_omega the
    // common-mode pole is sigma_omega sqrt(N) / sigma_n rad/s, so the -3 dB bandwidth tends
    // to q sqrt(N) / (2 pi 3600 sigma_n) Hz (half power: at the pole).
    const double sigmaN = 0.1;
    const GyroArrayModel array = GyroArrayModel::identical(6, 200.0, 6.0, 100.0);
    const double slopeHzPerQ = std::sqrt(6.0) / (2.0 * kPi * 3600.0 * sigmaN);
    for (double qOmega : {1e5, 1e6, 1e7}) {
        const double bandwidth = *bandwidthHz(ContinuousDirectResponse(array, qOmega));
        const double asymptote = slopeHzPerQ * qOmega;
        EXPECT_NEAR(bandwidth, asymptote, 0.01 * asymptote) << qOmega;
    }
    // The paper's fit BW = 0.001027 q + 0.04304 (Table 1), from its ADXRS300 array.
    const double b5 = *bandwidthHz(ContinuousDirectResponse(array, 1e5));
    const double b7 = *bandwidthHz(ContinuousDirectResponse(array, 1e7));
    const double slope = (b7 - b5) / (1e7 - 1e5);
    EXPECT_NEAR(slope, 0.001027, 0.1 * 0.001027);
}

TEST(ContinuousResponse, LargeQOmegaWithDifferentGyrosIsTheCommonModeFirstOrder) {
    // One eigensolver on R^-1/2 Q_c R^-1/2 loses the bias poles at q_omega >= 1e9 (its
    // eigenvalues span 1e18). For large sigma_omega the response is the
    // common mode alone: H(s) = mu / (s + mu), mu^2 = sigma_omega^2 1^T R^-1 1, up to terms
    // of order s_b^2 / sigma_omega^2 (1e-15 here); H(0) = 1 (directDcGainTheory agrees).
    const ArraySpec spec{{6.0, 7.2, 4.8, 6.0}, {100.0, 200.0, 150.0, 300.0}, 0.0, 200.0};
    const Eigen::VectorXd sigmaN = spec.arwDps();
    const double onesRInverseOnes = sigmaN.array().square().inverse().sum(); // R1 diagonal
    for (double qOmega : {1e7, 1e8, 1e9, 1e10, 1e12}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        const double mu = sigmaOmegaDpsPerSqrtS(qOmega) * std::sqrt(onesRInverseOnes);
        const ContinuousDirectResponse response(spec.model(), qOmega);
        EXPECT_NEAR(directDcGainTheory(spec.model(), qOmega), 1.0, 1e-12);
        for (double f : {0.0, 1e-3, 1.0, mu / (2.0 * kPi), 1e3 * mu}) {
            const std::complex<double> expected =
                mu / (std::complex<double>(0.0, 2.0 * kPi * f) + mu);
            EXPECT_LT(std::abs(response.at(f) - expected), 1e-6) << f << " Hz: " << response.at(f);
        }
        const double expectedBandwidth = mu / (2.0 * kPi);
        EXPECT_NEAR(*bandwidthHz(response), expectedBandwidth, 1e-6 * expectedBandwidth);
    }
}

// ---------------------------------------------------------------- discrete response

TEST(DiscreteResponse, MatchesTheTextbookSteadyFilter) {
    const ArraySpec spec = fastMixedSpec();
    for (double qOmega : {10.0, 100.0, 1e3, 1e4}) {
        SCOPED_TRACE("q_omega " + std::to_string(qOmega));
        const Eigen::MatrixXd k = textbookSteadyGain(spec, qOmega);
        const DiscreteResponse response = discreteDirectResponse(spec.model(), qOmega);
        EXPECT_EQ(response.maxFrequencyHz(), 50.0);
        for (double f : {1e-3, 1e-2, 0.1, 0.5, 1.0, 3.0, 10.0, 30.0, 49.9, 50.0}) {
            const std::complex<double> expected = textbookDiscreteResponse(k, spec.fsHz, f);
            EXPECT_LT(std::abs(response.at(f) - expected), 1e-6 * std::abs(expected)) << f << " Hz";
        }
    }
}

TEST(DiscreteResponse, AgreesWithTheContinuousOneWellBelowNyquist) {
    // The discrete filter is the continuous one up to terms of order mu T (mu the
    // common-mode pole): 0.0034 at q_omega 1e2 and 0.034 at 1e3 (pole 1.1 Hz), fs = 200 Hz.
    const ArraySpec spec = identicalSpec(6, 200.0, 6.0, 100.0);
    for (double qOmega : {1e2, 1e3}) {
        const DiscreteResponse discrete = discreteDirectResponse(spec.model(), qOmega);
        const ContinuousDirectResponse continuous(spec.model(), qOmega);
        const double muT = IdenticalClosedForm(6, 6.0, 100.0, qOmega).poleRadPerS / spec.fsHz;
        double worst = 0.0;
        for (double f : logSpacedFrequencies(1e-3, spec.fsHz / 50.0, 10)) {
            worst = std::max(worst, std::abs(discrete.at(f) - continuous.at(f)));
        }
        EXPECT_LT(worst, muT) << qOmega;
        EXPECT_GT(worst, 0.1 * muT) << qOmega; // the two are different filters
    }
}

TEST(DiscreteResponse, IsFlatAtVeryLargeQOmega) {
    // With omega free the direct filter outputs c^T (y - b_hat), c^T 1 = 1, and a common
    // rate does not reach b_hat (it cancels in the differences).
    const ArraySpec spec{{6.0, 7.2, 4.8, 6.0}, {100.0, 200.0, 150.0, 300.0}, 0.0, 200.0};
    const DiscreteResponse response = discreteDirectResponse(spec.model(), 1e12);
    for (double f : {0.0, 1e-3, 1.0, 50.0, 100.0}) {
        EXPECT_NEAR(std::abs(response.at(f)), 1.0, 1e-9) << f;
    }
}

TEST(DiscreteResponse, OfAHandMadeModalForm) {
    // One mode: H(z) = d^T 1 + c g^T 1 / (1 - lambda z^-1).
    ModalForm form;
    form.eigenvalues = Eigen::Vector2d(0.9, 1.0);
    form.modalInput = Eigen::MatrixXd::Zero(2, 3);
    form.modalInput.row(0) << 0.1, 0.2, 0.3;
    form.modalOutput = Eigen::Vector2d(0.5, 7.0); // the second mode is never driven
    form.outputFromReading = Eigen::Vector3d(0.1, 0.1, 0.05);
    const DiscreteResponse response(form, 10.0);
    EXPECT_EQ(response.maxFrequencyHz(), 5.0);
    for (double f : {0.0, 0.3, 1.0, 5.0}) {
        const std::complex<double> zInverse = std::polar(1.0, -2.0 * kPi * f / 10.0);
        const std::complex<double> expected = 0.25 + 0.5 * 0.6 / (1.0 - 0.9 * zInverse);
        EXPECT_LT(std::abs(response.at(f) - expected), 1e-14) << f;
    }
}

// ---------------------------------------------------------------- doubling vs recursion

// Largest |a - b| entry relative to b's largest entry.
double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// The posterior covariance of the sample-by-sample recursion (the engine without its fast
// path, on its dense covariance, on zeros), run until its gain K = P H^T R^-1 moves by less than
// 1e-14 of its largest entry over 2^16 samples. (The engine's own switch to its fast path stops
// earlier: its rounding floor is set by the unbounded mean-bias variance, which leaves slow gains
// off by up to ~1e-6.)
Eigen::MatrixXd convergedRecursionCovariance(const ScalarMeasurementModel& model) {
    const auto engine = detail::makeKalmanEngine(model, false, detail::CovarianceLayout::Dense);
    constexpr Eigen::Index kBlock = Eigen::Index{1} << 16;
    const Eigen::MatrixXd zeros = Eigen::MatrixXd::Zero(model.readingCount(), kBlock);
    Eigen::VectorXd scratch(kBlock);
    const auto gain = [&] {
        return Eigen::MatrixXd(engine->covariance().leftCols(model.measurementCount()) *
                               model.noiseVariance.cwiseInverse().asDiagonal());
    };
    Eigen::MatrixXd previous = gain();
    for (int block = 0; block < 200; ++block) {
        engine->process(zeros, scratch);
        const Eigen::MatrixXd k = gain();
        const double change = relativeDifference(k, previous);
        previous = k;
        if (change < 1e-14) {
            return engine->covariance();
        }
    }
    ADD_FAILURE() << "the recursion has not converged in 200 * 2^16 samples";
    return engine->covariance();
}

// The doubling's steady filter against the recursion run to convergence: the gain K
// (S x M, on the scale of its largest entry) and, for a rate common to all gyros, the -3 dB
// bandwidth of the discrete response (the recursion's through the modal form the engine
// would build from its covariance) and the DC gain (against theory).
void expectSameSteadyFilter(const ScalarMeasurementModel& model, double fsHz, double dcGainTheory) {
    const std::optional<ModalForm> doubled = steadyStateByDoubling(model);
    ASSERT_TRUE(doubled.has_value());
    const std::optional<detail::ModalDecomposition> recursed = detail::modalDecomposition(
        convergedRecursionCovariance(model), model.noiseVariance, model.readingTransform,
        model.outputFromState, model.outputFromReading);
    ASSERT_TRUE(recursed.has_value());
    ASSERT_EQ(doubled->gain.rows(), model.stateCount());
    ASSERT_EQ(doubled->gain.cols(), model.measurementCount());
    EXPECT_LT(relativeDifference(doubled->gain, recursed->form.gain), 1e-9);
    const DiscreteResponse fromDoubling(*doubled, fsHz);
    const DiscreteResponse fromRecursion(recursed->form, fsHz);
    EXPECT_NEAR(std::abs(fromDoubling.at(0.0)), dcGainTheory, 1e-10 * dcGainTheory);
    const std::optional<double> bandwidth = bandwidthHz(fromRecursion);
    ASSERT_EQ(bandwidthHz(fromDoubling).has_value(), bandwidth.has_value());
    if (bandwidth) {
        EXPECT_NEAR(*bandwidthHz(fromDoubling), *bandwidth, 1e-9 * *bandwidth);
    }
}

// N = 2, 3, 6, unequal gyros, uncorrelated and correlated ARW (the ADXRS300-like slow bias
// modes make the recursion take ~1e6 samples).
std::vector<ArraySpec> unequalArrays() {
    return {
        ArraySpec{{6.0, 9.0}, {100.0, 300.0}, 0.0, 200.0},
        ArraySpec{{1.0, 2.0, 3.0}, {100.0, 300.0, 900.0}, -0.3, 200.0},
        ArraySpec{
            {6.2, 5.0, 7.0, 6.0, 8.0, 4.5}, {100.0, 150.0, 80.0, 120.0, 200.0, 90.0}, 0.2, 200.0},
        fastMixedSpec()};
}

TEST(SteadyStateByDoubling, DirectModelEqualsTheRecursionForQOmegaFrom1To1e10) {
    for (const ArraySpec& spec : unequalArrays()) {
        for (double qOmega : {1.0, 10.0, 1e2, 1e4, 1e6, 1e8, 1e10}) {
            SCOPED_TRACE("N " + std::to_string(spec.gyroCount()) + ", q_omega " +
                         std::to_string(qOmega));
            expectSameSteadyFilter(directModel(spec.model(), qOmega, {}), spec.fsHz,
                                   dcGainByHand(spec, qOmega));
        }
    }
}

TEST(SteadyStateByDoubling, OnTheBlocksOfIdenticalGyrosEqualsTheDenseRecursion) {
    // Identical gyros: the whitened measured process noise is diagonal, so the doubling runs
    // on each measured state alone.
    for (const ArraySpec& spec :
         {identicalSpec(6, 200.0, 6.0, 600.0), identicalSpec(16, 100.0, 3.0, 2000.0)}) {
        for (double qOmega : {10.0, 1e4, 1e8}) {
            SCOPED_TRACE("N " + std::to_string(spec.gyroCount()) + ", q_omega " +
                         std::to_string(qOmega));
            expectSameSteadyFilter(directModel(spec.model(), qOmega, {}), spec.fsHz,
                                   dcGainByHand(spec, qOmega));
        }
        SCOPED_TRACE("N " + std::to_string(spec.gyroCount()) + ", differencing");
        expectSameSteadyFilter(differencingModel(spec.model(), {}), spec.fsHz, 1.0);
    }
}

TEST(SteadyStateByDoubling, DifferencingModelEqualsTheRecursion) {
    for (const ArraySpec& spec : unequalArrays()) {
        SCOPED_TRACE("N " + std::to_string(spec.gyroCount()));
        // A common rate cancels in the differences: the response is flat at 1.
        expectSameSteadyFilter(differencingModel(spec.model(), {}), spec.fsHz, 1.0);
    }
}

TEST(SteadyStateByDoubling, KeepsTheMeanBiasModeUndriven) {
    // The mean bias (the last model state) is unobservable: one mode with eigenvalue 1 and
    // no input, and its gain row is the closed form K_u = Q_um P^-1, not zero.
    const ArraySpec spec = unequalArrays()[2];
    for (double qOmega : {1.0, 1e4, 1e10}) {
        const ScalarMeasurementModel model = directModel(spec.model(), qOmega, {});
        const ModalForm form = *steadyStateByDoubling(model);
        int undriven = 0;
        for (Eigen::Index j = 0; j < form.eigenvalues.size(); ++j) {
            if (form.modalInput.row(j).isZero(0.0)) {
                ++undriven;
                EXPECT_EQ(form.eigenvalues(j), 1.0);
            } else {
                EXPECT_LT(form.eigenvalues(j), 1.0);
                EXPECT_GE(form.eigenvalues(j), 0.0);
            }
        }
        EXPECT_EQ(undriven, 1) << qOmega;
        EXPECT_GT(form.gain.bottomRows(1).cwiseAbs().maxCoeff(), 0.0) << qOmega;
    }
}

TEST(SteadyStateByDoubling, GivesUpWhereAMeasuredDirectionHasNoProcessNoise) {
    // Two of three gyros without drift: the differencing model's measured states have a
    // direction without process noise, whose gain only decays to 0 in the limit. The
    // doubling leaves that case to the recursion.
    const ArraySpec spec{{6.0, 6.0, 6.0}, {0.0, 0.0, 600.0}, 0.0, 200.0};
    const ScalarMeasurementModel model = differencingModel(spec.model(), {});
    EXPECT_FALSE(steadyStateByDoubling(model).has_value());
    // convergedModalForm then runs the recursion, whose gain decays only like 1/samples here:
    // within a small budget it reports that it has not converged.
    EXPECT_THROW(convergedModalForm(model, 10'000), std::runtime_error);
}

// ---------------------------------------------------------------- differencing

TEST(DifferencingResponse, IsFlatAndHasNoBandwidth) {
    // A rate common to all gyros cancels in the differences: omega_hat = mean(y) - mean(b_hat)
    // passes it unchanged at every frequency.
    for (const ArraySpec& spec : {identicalSpec(6, 200.0, 6.0, 100.0), fastMixedSpec()}) {
        const DiscreteResponse response = discreteDifferencingResponse(spec.model());
        for (double f : logSpacedFrequencies(1e-4, 0.5 * spec.fsHz, 5)) {
            EXPECT_NEAR(std::abs(response.at(f)), 1.0, 1e-9) << f;
            EXPECT_NEAR(std::arg(response.at(f)), 0.0, 1e-9) << f;
        }
        EXPECT_NEAR(std::abs(response.at(0.0)), 1.0, 1e-9);
        EXPECT_FALSE(bandwidthHz(response).has_value());
    }
}

// ---------------------------------------------------------------- Bode helpers

class FunctionResponse final : public TransferFunction {
public:
    FunctionResponse(std::function<std::complex<double>(double)> h, double maxHz)
        : h_(std::move(h))
        , maxHz_(maxHz) {}
    std::complex<double> at(double frequencyHz) const override { return h_(frequencyHz); }
    double maxFrequencyHz() const override { return maxHz_; }

private:
    std::function<std::complex<double>(double)> h_;
    double maxHz_;
};

std::complex<double> firstOrder(double f, double cornerHz) {
    return 1.0 / std::complex<double>(1.0, f / cornerHz);
}

TEST(Bode, FirstOrderMagnitudeAndPhase) {
    const double cornerHz = 2.0;
    const FunctionResponse response([&](double f) { return firstOrder(f, cornerHz); }, 1e4);
    const std::vector<double> f = logSpacedFrequencies(1e-3, 1e3, 20);
    const BodeCurve curve = bode(response, f);
    ASSERT_EQ(curve.frequencyHz.size(), f.size());
    ASSERT_EQ(curve.magnitudeDb.size(), f.size());
    ASSERT_EQ(curve.phaseDeg.size(), f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double ratio = f[i] / cornerHz;
        EXPECT_EQ(curve.frequencyHz[i], f[i]);
        EXPECT_NEAR(curve.magnitudeDb[i], -10.0 * std::log10(1.0 + ratio * ratio), 1e-12);
        EXPECT_NEAR(curve.phaseDeg[i], -std::atan(ratio) * 180.0 / kPi, 1e-10);
        if (i > 0) {
            EXPECT_LT(curve.phaseDeg[i], curve.phaseDeg[i - 1]);
        }
    }
    // At the corner: -3.0103 dB and -45 degrees.
    const BodeCurve corner = bode(response, {cornerHz});
    EXPECT_NEAR(corner.magnitudeDb[0], -10.0 * std::log10(2.0), 1e-12);
    EXPECT_NEAR(corner.phaseDeg[0], -45.0, 1e-12);
    const std::optional<double> bandwidth = bandwidthHz(response);
    ASSERT_TRUE(bandwidth.has_value());
    EXPECT_NEAR(*bandwidth, cornerHz, 1e-9 * cornerHz);
    EXPECT_NEAR(std::abs(response.at(*bandwidth)), kHalfPower, 1e-9);
}

TEST(Bode, PhaseIsUnwrappedPastMinus180) {
    // Third-order low-pass: phase -3 atan(f/fc), from 0 to nearly -270 degrees.
    const double cornerHz = 1.0;
    const FunctionResponse thirdOrder(
        [&](double f) { return std::pow(firstOrder(f, cornerHz), 3); }, 1e4);
    const std::vector<double> f = logSpacedFrequencies(1e-2, 1e3, 20);
    const BodeCurve curve = bode(thirdOrder, f);
    for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_NEAR(curve.phaseDeg[i], -3.0 * std::atan(f[i] / cornerHz) * 180.0 / kPi, 1e-9);
        EXPECT_NEAR(curve.magnitudeDb[i],
                    -30.0 * std::log10(1.0 + f[i] * f[i] / (cornerHz * cornerHz)), 1e-9);
    }
    EXPECT_LT(curve.phaseDeg.back(), -260.0);

    // A pure delay tau: phase -360 f tau without bound, on a grid of < 180 degree steps.
    const double delayS = 0.05;
    const FunctionResponse delay(
        [&](double fHz) { return std::polar(1.0, -2.0 * kPi * fHz * delayS); }, 1e4);
    std::vector<double> linear;
    for (int i = 0; i <= 400; ++i) {
        linear.push_back(0.25 * i); // 0 .. 100 Hz: 4.5 degrees a step, down to -1800 degrees
    }
    const BodeCurve delayCurve = bode(delay, linear);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        EXPECT_NEAR(delayCurve.phaseDeg[i], -360.0 * linear[i] * delayS, 1e-9) << linear[i];
        EXPECT_NEAR(delayCurve.magnitudeDb[i], 0.0, 1e-12);
    }
}

TEST(Bandwidth, NulloptWhenTheResponseNeverDrops) {
    const FunctionResponse flat([](double) { return std::complex<double>(2.0, 0.0); }, 100.0);
    EXPECT_FALSE(bandwidthHz(flat).has_value());
    // Drops 3 dB only above its maximum frequency.
    const FunctionResponse lowPass([](double f) { return firstOrder(f, 50.0); }, 10.0);
    EXPECT_FALSE(bandwidthHz(lowPass).has_value());
}

TEST(LogSpacedFrequencies, EndpointsCountAndSpacing) {
    const std::vector<double> f = logSpacedFrequencies(0.01, 100.0, 10);
    ASSERT_EQ(f.size(), 41u); // 4 decades * 10 + 1
    EXPECT_EQ(f.front(), 0.01);
    EXPECT_NEAR(f.back(), 100.0, 1e-12 * 100.0);
    for (std::size_t i = 1; i < f.size(); ++i) {
        EXPECT_NEAR(f[i] / f[i - 1], std::pow(10.0, 0.1), 1e-12);
    }
    // Not a whole number of decades: ceil(log10(2) * 10) + 1 = 5 points, still ending at max.
    const std::vector<double> g = logSpacedFrequencies(1.0, 2.0, 10);
    ASSERT_EQ(g.size(), 5u);
    EXPECT_EQ(g.front(), 1.0);
    EXPECT_NEAR(g.back(), 2.0, 1e-14);
    const std::vector<double> one = logSpacedFrequencies(1.0, 10.0, 1);
    ASSERT_EQ(one.size(), 2u);
    EXPECT_NEAR(one[1], 10.0, 1e-13);
}

TEST(InvalidArguments, Throw) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(logSpacedFrequencies(0.0, 10.0, 10), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(-1.0, 10.0, 10), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(10.0, 10.0, 10), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(10.0, 1.0, 10), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(1.0, 10.0, 0), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(1.0, 10.0, -3), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(nan, 10.0, 10), std::invalid_argument);
    EXPECT_THROW(logSpacedFrequencies(1.0, nan, 10), std::invalid_argument);

    const GyroArrayModel array = GyroArrayModel::identical(4, 100.0, 6.0, 300.0);
    for (double q : {0.0, -1.0, nan, inf}) {
        EXPECT_THROW(ContinuousDirectResponse(array, q), std::invalid_argument) << q;
        EXPECT_THROW(directDcGainTheory(array, q), std::invalid_argument) << q;
        EXPECT_THROW(discreteDirectResponse(array, q), std::invalid_argument) << q;
    }
    FilterOptions badOptions;
    badOptions.initialBiasVarianceDps2 = -1.0;
    EXPECT_THROW(discreteDirectResponse(array, 1e3, badOptions), std::invalid_argument);
    EXPECT_THROW(discreteDifferencingResponse(array, badOptions), std::invalid_argument);
}

TEST(InvalidArguments, InfiniteMaximumFrequencyThrows) {
    // max = inf would pass "max > min", and ceil(inf) converted to std::size_t is undefined.
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(logSpacedFrequencies(1.0, inf, 10), std::invalid_argument);
}

} // namespace
} // namespace vgyro
