// Tests of the array simulator: the normal generator, the input rate profiles, the
// simulated noise statistics against theory, and the paper's presets.

#include "core/sim/array_simulator.hpp"
#include "core/sim/normal_generator.hpp"
#include "core/sim/rate_profile.hpp"
#include "core/sim/scenarios.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

namespace vgyro {
namespace {

constexpr double kPi = std::numbers::pi;

// Sample statistics written out here, independent of the code under test.
double mean(const Eigen::VectorXd& x) {
    return x.sum() / static_cast<double>(x.size());
}

double stddev(const Eigen::VectorXd& x) {
    const double m = mean(x);
    return std::sqrt((x.array() - m).square().sum() / static_cast<double>(x.size() - 1));
}

double correlation(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    const Eigen::ArrayXd dx = x.array() - mean(x);
    const Eigen::ArrayXd dy = y.array() - mean(y);
    return (dx * dy).sum() / std::sqrt(dx.square().sum() * dy.square().sum());
}

double lagOneAutocorrelation(const Eigen::VectorXd& x) {
    const Eigen::Index n = x.size();
    return correlation(x.head(n - 1), x.tail(n - 1));
}

// Gyro outputs minus the true rate (one row per gyro, as a column vector per gyro).
Eigen::VectorXd errorOfGyro(const Recording& r, Eigen::Index gyro) {
    return r.ratesDps.row(gyro).transpose() - *r.referenceDps;
}

Eigen::MatrixXd equalCorrelation(int n, double rho) {
    return (1.0 - rho) * Eigen::MatrixXd::Identity(n, n) + rho * Eigen::MatrixXd::Ones(n, n);
}

// Per-sample white-noise std from a data-sheet ARW: (ARW / 60) * sqrt(fs).
double whiteStdDps(double arwDegPerSqrtHour, double fsHz) {
    return arwDegPerSqrtHour / 60.0 * std::sqrt(fsHz);
}

GyroArrayModel arrayWithArw(const std::vector<double>& arwDegPerSqrtHour, double fsHz,
                            double rrwDegPerHourPerSqrtHour,
                            std::optional<Eigen::MatrixXd> correlationMatrix = std::nullopt) {
    std::vector<GyroNoise> gyros;
    for (double arw : arwDegPerSqrtHour) {
        gyros.push_back({arw / 60.0, rrwDegPerHourPerSqrtHour / 216000.0});
    }
    return GyroArrayModel(gyros, fsHz, std::move(correlationMatrix));
}

SimulationSpec spec(GyroArrayModel array, RateProfile input, double durationS, std::uint64_t seed,
                    Eigen::VectorXd initialBiasDps = {}) {
    return SimulationSpec{std::move(array), std::move(input), durationS, seed,
                          std::move(initialBiasDps)};
}

// ---------------------------------------------------------------- NormalGenerator

TEST(NormalGenerator, EngineIsTheStandardMt19937_64) {
    // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
    std::mt19937_64 engine;
    engine.discard(9999);
    EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(NormalGenerator, FollowsTheDocumentedPolarMethod) {
    // Re-derive the documented draw order from the raw engine.
    const std::uint64_t seed = 2024;
    std::mt19937_64 engine(seed);
    auto uniform = [&engine] { return std::ldexp(static_cast<double>(engine() >> 11), -52) - 1.0; };
    std::vector<double> expected;
    while (expected.size() < 2000) {
        const double u1 = uniform();
        const double u2 = uniform();
        const double s = u1 * u1 + u2 * u2;
        if (s > 0.0 && s < 1.0) {
            const double f = std::sqrt(-2.0 * std::log(s) / s);
            expected.push_back(u1 * f);
            expected.push_back(u2 * f);
        }
    }
    NormalGenerator generator(seed);
    for (double e : expected) {
        ASSERT_EQ(generator.next(), e);
    }
}

TEST(NormalGenerator, MomentsAndTailMatchTheStandardNormal) {
    constexpr int kCount = 1'000'000;
    const double n = kCount;
    NormalGenerator generator(12345);
    double sum = 0.0;
    double sum2 = 0.0;
    double sum3 = 0.0;
    double sum4 = 0.0;
    int beyondTwoSigma = 0;
    for (int i = 0; i < kCount; ++i) {
        const double x = generator.next();
        sum += x;
        sum2 += x * x;
        sum3 += x * x * x;
        sum4 += x * x * x * x;
        beyondTwoSigma += std::abs(x) > 2.0 ? 1 : 0;
    }
    const double m = sum / n;
    const double variance = sum2 / n - m * m;
    const double skewness = sum3 / n / std::pow(variance, 1.5);
    const double kurtosis = sum4 / n / (variance * variance);
    const double tailProbability = std::erfc(std::sqrt(2.0)); // P(|x| > 2) = 0.0455
    const double tailFraction = beyondTwoSigma / n;
    // Five standard errors each: mean 1/sqrt(n), variance sqrt(2/n), skewness sqrt(6/n),
    // kurtosis sqrt(24/n), a proportion sqrt(p(1-p)/n).
    EXPECT_NEAR(m, 0.0, 5.0 / std::sqrt(n));
    EXPECT_NEAR(variance, 1.0, 5.0 * std::sqrt(2.0 / n));
    EXPECT_NEAR(skewness, 0.0, 5.0 * std::sqrt(6.0 / n));
    EXPECT_NEAR(kurtosis, 3.0, 5.0 * std::sqrt(24.0 / n));
    EXPECT_NEAR(tailFraction, tailProbability,
                5.0 * std::sqrt(tailProbability * (1.0 - tailProbability) / n));
}

TEST(NormalGenerator, SameSeedSameSequenceOtherSeedOther) {
    NormalGenerator a(99);
    NormalGenerator b(99);
    NormalGenerator c(100);
    int differences = 0;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.next();
        ASSERT_EQ(x, b.next());
        differences += x != c.next() ? 1 : 0;
    }
    EXPECT_EQ(differences, 1000);
}

// ---------------------------------------------------------------- RateProfile

TEST(RateProfile, ConstantAndSine) {
    EXPECT_EQ(RateProfile::constant(25.0).rateDps(0.0), 25.0);
    EXPECT_EQ(RateProfile::constant(25.0).rateDps(1234.5), 25.0);

    // 50 sin(t): f = 1/(2 pi).
    const RateProfile paper = RateProfile::sine(50.0, 1.0 / (2.0 * kPi));
    EXPECT_NEAR(paper.rateDps(kPi / 2.0), 50.0, 1e-12);
    EXPECT_NEAR(paper.rateDps(kPi), 0.0, 1e-12);
    EXPECT_NEAR(paper.rateDps(1.0), 50.0 * std::sin(1.0), 1e-12);

    // 1 + 2 sin(pi t + pi/6): t = 0 -> 2, t = 1 -> 1 + 2 sin(7 pi/6) = 0, t = 1/3 -> 3.
    const RateProfile shifted = RateProfile::sine(2.0, 0.5, kPi / 6.0, 1.0);
    EXPECT_NEAR(shifted.rateDps(0.0), 2.0, 1e-12);
    EXPECT_NEAR(shifted.rateDps(1.0), 0.0, 1e-12);
    EXPECT_NEAR(shifted.rateDps(1.0 / 3.0), 3.0, 1e-12);
}

TEST(RateProfile, SwingFromAngleAndFromRate) {
    // The paper: A = 40 deg at 0.25 Hz -> 40 * 2 pi * 0.25 = 20 pi = 62.83 deg/s.
    const RateProfile swing = RateProfile::swingFromAngle(40.0, 0.25);
    EXPECT_NEAR(swing.rateDps(0.0), 0.0, 1e-12);
    EXPECT_NEAR(swing.rateDps(1.0), 20.0 * kPi, 1e-9); // a quarter period
    EXPECT_NEAR(swing.rateDps(3.0), -20.0 * kPi, 1e-9);
    EXPECT_NEAR(swing.rateDps(0.5), 20.0 * kPi * std::sin(kPi / 4.0), 1e-9);
    EXPECT_NE(swing.describe().find("62.83"), std::string::npos) << swing.describe();

    const RateProfile fromRate = RateProfile::swingFromRate(20.0 * kPi, 0.25);
    EXPECT_NEAR(std::get<rate::Swing>(fromRate.kind()).angleAmplitudeDeg, 40.0, 1e-12);
    EXPECT_NEAR(fromRate.rateDps(1.0), 20.0 * kPi, 1e-9);
}

TEST(RateProfile, StepAndRamp) {
    const RateProfile step = RateProfile::step(-5.0, 10.0, 2.0);
    EXPECT_EQ(step.rateDps(1.999), -5.0);
    EXPECT_EQ(step.rateDps(2.0), 10.0);
    EXPECT_EQ(step.rateDps(50.0), 10.0);

    const RateProfile ramp = RateProfile::ramp(3.0, 2.0, 1.0);
    EXPECT_EQ(ramp.rateDps(0.0), 3.0);
    EXPECT_EQ(ramp.rateDps(1.0), 3.0);
    EXPECT_NEAR(ramp.rateDps(4.5), 3.0 + 2.0 * 3.5, 1e-12);
}

TEST(RateProfile, ChirpFollowsItsFrequencyLaw) {
    // f0 = 1 Hz, f1 = 3 Hz over D = 10 s: cycles(t) = t + t^2/10 (instantaneous frequency
    // 1 + t/5), then 20 + 3 (t - 10).
    const RateProfile chirp = RateProfile::chirp(4.0, 1.0, 3.0, 10.0);
    // cycles = 1/4 at t^2 + 10 t - 2.5 = 0.
    EXPECT_NEAR(chirp.rateDps((-10.0 + std::sqrt(110.0)) / 2.0), 4.0, 1e-9);
    // cycles = 25/4 (a crest) at t^2 + 10 t - 62.5 = 0.
    EXPECT_NEAR(chirp.rateDps((-10.0 + std::sqrt(350.0)) / 2.0), 4.0, 1e-9);
    // After the sweep: cycles = 20 + 3/12 at t = 10 + 1/12.
    EXPECT_NEAR(chirp.rateDps(10.0 + 1.0 / 12.0), 4.0, 1e-9);
    EXPECT_NEAR(chirp.rateDps(10.0 + 1.0 / 6.0), 0.0, 1e-9);
    // Held at f1 after the sweep, phase continuous: f0 = 1, f1 = 2 Hz over 5 s ends at 7.5
    // cycles, so t = 5 + 1/8 s is at 7.75 cycles, a trough.
    const RateProfile shortChirp = RateProfile::chirp(4.0, 1.0, 2.0, 5.0);
    EXPECT_NEAR(shortChirp.rateDps(5.0 + 1.0 / 8.0), -4.0, 1e-9);
    EXPECT_NEAR(shortChirp.rateDps(5.0 - 1e-9), shortChirp.rateDps(5.0 + 1e-9), 1e-6);
    // Before t = 0 the frequency is f0.
    EXPECT_NEAR(chirp.rateDps(-0.25), -4.0, 1e-9);

    // Instantaneous frequency 1 + t/5 = 2 Hz at t = 5: zeros at cycles 7, 7.5, 8, i.e. at
    // t = (-10 + sqrt(380))/2, 5, (-10 + sqrt(420))/2, about a quarter second apart.
    EXPECT_NEAR(chirp.rateDps((-10.0 + std::sqrt(380.0)) / 2.0), 0.0, 1e-9);
    EXPECT_NEAR(chirp.rateDps(5.0), 0.0, 1e-9);
    EXPECT_NEAR(chirp.rateDps((-10.0 + std::sqrt(420.0)) / 2.0), 0.0, 1e-9);

    // Over (0.001, 9.999) s the cycles run from just above 0 to just under 20: zero crossings
    // at cycles 1/2, 1, ..., 39/2.
    int signChanges = 0;
    double previous = chirp.rateDps(0.001);
    for (int k = 1; k <= 200'000; ++k) {
        const double now = chirp.rateDps(0.001 + 9.998 * k / 200'000.0);
        signChanges += (now > 0.0) != (previous > 0.0) ? 1 : 0;
        previous = now;
    }
    EXPECT_EQ(signChanges, 39);
}

TEST(RateProfile, TableInterpolatesAndHoldsEnds) {
    const RateProfile table = RateProfile::table({0.0, 1.0, 3.0}, {0.0, 10.0, -10.0});
    EXPECT_EQ(table.rateDps(-1.0), 0.0);
    EXPECT_NEAR(table.rateDps(0.5), 5.0, 1e-12);
    EXPECT_EQ(table.rateDps(1.0), 10.0);
    EXPECT_NEAR(table.rateDps(2.0), 0.0, 1e-12);
    EXPECT_NEAR(table.rateDps(2.5), -5.0, 1e-12);
    EXPECT_EQ(table.rateDps(3.0), -10.0);
    EXPECT_EQ(table.rateDps(100.0), -10.0);

    const RateProfile single = RateProfile::table({2.0}, {7.0});
    EXPECT_EQ(single.rateDps(0.0), 7.0);
    EXPECT_EQ(single.rateDps(9.0), 7.0);
}

TEST(RateProfile, SegmentsRunEachPieceOnItsOwnClock) {
    const RateProfile segments = RateProfile::segments(
        {0.0, 10.0, 20.0}, {RateProfile::constant(3.0), RateProfile::sine(2.0, 0.25),
                            RateProfile::step(-1.0, 5.0, 1.0)});
    EXPECT_EQ(segments.rateDps(-4.0), 3.0); // the first piece also before its start
    EXPECT_EQ(segments.rateDps(9.999), 3.0);
    EXPECT_EQ(segments.rateDps(10.0), 0.0); // sin(0): the sine restarts at its piece's start
    EXPECT_NEAR(segments.rateDps(11.0), 2.0, 1e-12); // a quarter period later
    EXPECT_EQ(segments.rateDps(20.5), -1.0);         // the step sits 1 s into its piece
    EXPECT_EQ(segments.rateDps(21.0), 5.0);
    EXPECT_EQ(segments.rateDps(1e6), 5.0);
    const std::string text = segments.describe();
    EXPECT_NE(text.find("constant 3 deg/s from 0 s; sine 2 deg/s, 0.25 Hz from 10 s"),
              std::string::npos)
        << text;
}

TEST(RateProfile, DescribeNamesKindAndUnits) {
    EXPECT_EQ(RateProfile::constant(25.0).describe(), "constant 25 deg/s");
    EXPECT_EQ(RateProfile::sine(50.0, 0.25).describe(), "sine 50 deg/s, 0.25 Hz");
    EXPECT_NE(RateProfile::chirp(1.0, 0.1, 5.0, 60.0).describe().find("0.1 -> 5 Hz"),
              std::string::npos);
    EXPECT_NE(RateProfile::table({0.0, 4.0}, {1.0, 2.0}).describe().find("2 points"),
              std::string::npos);
}

TEST(RateProfile, InvalidParametersThrow) {
    const double nan = std::nan("");
    const double inf = HUGE_VAL;
    EXPECT_THROW(RateProfile::constant(nan), std::invalid_argument);
    EXPECT_THROW(RateProfile::sine(1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::sine(1.0, -1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::sine(inf, 1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::sine(1.0, 1.0, nan), std::invalid_argument);
    EXPECT_THROW(RateProfile::swingFromAngle(40.0, 0.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::swingFromRate(40.0, 0.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::swingFromAngle(nan, 1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::step(0.0, inf, 1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::ramp(0.0, 1.0, nan), std::invalid_argument);
    EXPECT_THROW(RateProfile::chirp(1.0, 0.0, 2.0, 1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::chirp(1.0, 1.0, -2.0, 1.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::chirp(1.0, 1.0, 2.0, 0.0), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({}, {}), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({0.0, 1.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({0.0, nan}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(RateProfile::table({0.0, 1.0}, {1.0, inf}), std::invalid_argument);
    EXPECT_THROW(RateProfile(rate::Sine{1.0, 0.0, 0.0, 0.0}), std::invalid_argument);
    const RateProfile still = RateProfile::constant(0.0);
    EXPECT_THROW(RateProfile::segments({}, {}), std::invalid_argument);
    EXPECT_THROW(RateProfile::segments({0.0, 1.0}, {still}), std::invalid_argument);
    EXPECT_THROW(RateProfile::segments({1.0, 1.0}, {still, still}), std::invalid_argument);
    EXPECT_THROW(RateProfile::segments({0.0, inf}, {still, still}), std::invalid_argument);
    try {
        RateProfile::sine(1.0, 0.0);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("frequency"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------- simulator

TEST(ArraySimulator, WhiteNoiseStdMatchesArwTimesSqrtFs) {
    constexpr double kFsHz = 200.0;
    const Recording r = simulateArray(spec(arrayWithArw({6.2, 6.2, 6.2, 6.2}, kFsHz, 0.0),
                                           RateProfile::sine(50.0, 0.3), 1000.0, 1));
    const double k = static_cast<double>(r.sampleCount());
    const double theoryStd = whiteStdDps(6.2, kFsHz); // 1.4614 deg/s
    for (Eigen::Index i = 0; i < r.gyroCount(); ++i) {
        SCOPED_TRACE(i);
        const Eigen::VectorXd error = errorOfGyro(r, i);
        // Standard errors: std sigma/sqrt(2K), mean sigma/sqrt(K), autocorrelation 1/sqrt(K).
        EXPECT_NEAR(stddev(error), theoryStd, 5.0 * theoryStd / std::sqrt(2.0 * k));
        EXPECT_NEAR(mean(error), 0.0, 5.0 * theoryStd / std::sqrt(k));
        EXPECT_NEAR(lagOneAutocorrelation(error), 0.0, 5.0 / std::sqrt(k));
    }
}

TEST(ArraySimulator, BiasIncrementStdMatchesRrwTimesSqrtT) {
    constexpr double kFsHz = 100.0;
    const double arw = 1e-4;
    const double rrw = 600.0;
    const Recording r = simulateArray(
        spec(arrayWithArw({arw, arw, arw}, kFsHz, rrw), RateProfile::constant(25.0), 2000.0, 2));
    const double biasStepStd = rrw / 216000.0 * std::sqrt(1.0 / kFsHz); // 2.78e-4 deg/s
    // A difference of errors also holds two white-noise samples.
    const double whiteStd = whiteStdDps(arw, kFsHz);
    const double theoryStd = std::sqrt(biasStepStd * biasStepStd + 2.0 * whiteStd * whiteStd);
    for (Eigen::Index i = 0; i < r.gyroCount(); ++i) {
        SCOPED_TRACE(i);
        const Eigen::VectorXd error = errorOfGyro(r, i);
        const Eigen::Index k = error.size();
        const Eigen::VectorXd increments = error.tail(k - 1) - error.head(k - 1);
        const double n = static_cast<double>(increments.size());
        EXPECT_NEAR(stddev(increments), theoryStd, 5.0 * theoryStd / std::sqrt(2.0 * n));
        // Random-walk steps are independent (white noise alone would give -0.5).
        EXPECT_NEAR(lagOneAutocorrelation(increments), 0.0, 5.0 / std::sqrt(n));
        // No initial bias given: the walk starts at zero.
        EXPECT_NEAR(error(0), 0.0, 5.0 * whiteStd);
    }
}

TEST(ArraySimulator, CorrelatedArwGivesItsCorrelationBack) {
    constexpr double kFsHz = 100.0;
    const std::vector<double> arw = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
    for (double rho : {0.5, -0.15}) {
        SCOPED_TRACE(rho);
        const Recording r =
            simulateArray(spec(arrayWithArw(arw, kFsHz, 0.0, equalCorrelation(6, rho)),
                               RateProfile::constant(0.0), 2000.0, 3));
        const double k = static_cast<double>(r.sampleCount());
        for (Eigen::Index i = 0; i < 6; ++i) {
            const double theoryStd = whiteStdDps(arw[static_cast<std::size_t>(i)], kFsHz);
            EXPECT_NEAR(stddev(errorOfGyro(r, i)), theoryStd, 5.0 * theoryStd / std::sqrt(2.0 * k));
            for (Eigen::Index j = i + 1; j < 6; ++j) {
                // Standard error of a sample correlation: (1 - rho^2) / sqrt(K).
                EXPECT_NEAR(correlation(errorOfGyro(r, i), errorOfGyro(r, j)), rho,
                            5.0 * (1.0 - rho * rho) / std::sqrt(k))
                    << "gyros " << i + 1 << ", " << j + 1;
            }
        }
    }
}

TEST(ArraySimulator, PerGyroArwRecoveredAndUncorrelatedByDefault) {
    constexpr double kFsHz = 100.0;
    const std::vector<double> arw = {1.0, 3.0, 10.0};
    const Recording r =
        simulateArray(spec(arrayWithArw(arw, kFsHz, 0.0), RateProfile::constant(-7.0), 2000.0, 4));
    const double k = static_cast<double>(r.sampleCount());
    for (Eigen::Index i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        const double theoryStd = whiteStdDps(arw[static_cast<std::size_t>(i)], kFsHz);
        EXPECT_NEAR(stddev(errorOfGyro(r, i)), theoryStd, 5.0 * theoryStd / std::sqrt(2.0 * k));
        for (Eigen::Index j = i + 1; j < 3; ++j) {
            EXPECT_NEAR(correlation(errorOfGyro(r, i), errorOfGyro(r, j)), 0.0, 5.0 / std::sqrt(k));
        }
    }
}

TEST(ArraySimulator, SamplesFollowEquationOneInTheDocumentedDrawOrder) {
    // Recompute the first samples from the same normal stream: per sample two white draws,
    // then two bias draws. The Cholesky factor here comes from Eigen.
    constexpr double kFsHz = 50.0;
    const std::vector<double> arwDps = {2.0 / 60.0, 5.0 / 60.0};
    const std::vector<double> rrwDps = {300.0 / 216000.0, 900.0 / 216000.0};
    const GyroArrayModel array({{arwDps[0], rrwDps[0]}, {arwDps[1], rrwDps[1]}}, kFsHz,
                               equalCorrelation(2, 0.3));
    Eigen::Vector2d biasDps(1.0, -1.0);
    const RateProfile input = RateProfile::sine(10.0, 1.0);
    const Recording r = simulateArray(spec(array, input, 1.0, 77, biasDps));

    Eigen::Matrix2d covariance;
    covariance << arwDps[0] * arwDps[0], 0.3 * arwDps[0] * arwDps[1], 0.3 * arwDps[0] * arwDps[1],
        arwDps[1] * arwDps[1];
    const Eigen::Matrix2d factor = Eigen::LLT<Eigen::Matrix2d>(covariance * kFsHz).matrixL();
    NormalGenerator normal(77);
    ASSERT_EQ(r.sampleCount(), 50);
    for (Eigen::Index k = 0; k < r.sampleCount(); ++k) {
        SCOPED_TRACE(k);
        Eigen::Vector2d z;
        z(0) = normal.next();
        z(1) = normal.next();
        const Eigen::Vector2d expected =
            Eigen::Vector2d::Constant(input.rateDps(static_cast<double>(k) / kFsHz)) + biasDps +
            factor * z;
        EXPECT_NEAR(r.ratesDps(0, k), expected(0), 1e-12);
        EXPECT_NEAR(r.ratesDps(1, k), expected(1), 1e-12);
        biasDps(0) += rrwDps[0] * std::sqrt(1.0 / kFsHz) * normal.next();
        biasDps(1) += rrwDps[1] * std::sqrt(1.0 / kFsHz) * normal.next();
    }
}

TEST(ArraySimulator, SameSeedIsBitIdenticalOtherSeedDiffers) {
    const SimulationSpec s =
        spec(arrayWithArw({6.2, 1.0, 3.0}, 100.0, 100.0, equalCorrelation(3, 0.2)),
             RateProfile::chirp(20.0, 0.1, 5.0, 10.0), 20.0, 5);
    const Recording a = simulateArray(s);
    const Recording b = simulateArray(s);
    EXPECT_TRUE(a.ratesDps == b.ratesDps);
    SimulationSpec other = s;
    other.seed = 6;
    const Recording c = simulateArray(other);
    EXPECT_TRUE((a.ratesDps.array() != c.ratesDps.array()).all());
}

TEST(ArraySimulator, BlocksConcatenateToTheWholeRun) {
    const GyroArrayModel array = arrayWithArw({6.2, 6.2}, 100.0, 600.0);
    const RateProfile input = RateProfile::ramp(1.0, 0.5, 0.3);
    ArraySimulator whole(array, input, 11, Eigen::Vector2d(0.2, -0.2));
    ArraySimulator pieces(array, input, 11, Eigen::Vector2d(0.2, -0.2));
    const Recording all = whole.nextBlock(300);
    const Recording first = pieces.nextBlock(37);
    const Recording second = pieces.nextBlock(263);
    EXPECT_EQ(pieces.samplesGenerated(), 300);
    EXPECT_TRUE(all.ratesDps.leftCols(37) == first.ratesDps);
    EXPECT_TRUE(all.ratesDps.rightCols(263) == second.ratesDps);
    EXPECT_EQ(second.timeS(0), 37.0 / 100.0);
    EXPECT_TRUE(all.referenceDps->tail(263) == *second.referenceDps);
}

TEST(ArraySimulator, TimeStampsReferenceAndSampleCount) {
    constexpr double kFsHz = 50.0;
    const RateProfile input = RateProfile::chirp(30.0, 0.2, 4.0, 2.0);
    const Recording r =
        simulateArray(spec(arrayWithArw({6.2, 6.2, 6.2}, kFsHz, 100.0), input, 3.0, 8));
    EXPECT_NO_THROW(r.validate());
    ASSERT_EQ(r.sampleCount(), 150);
    ASSERT_TRUE(r.referenceDps.has_value());
    EXPECT_EQ(r.fsHz, kFsHz);
    for (Eigen::Index k = 0; k < r.sampleCount(); ++k) {
        const double t = static_cast<double>(k) / kFsHz;
        ASSERT_EQ(r.timeS(k), t);
        ASSERT_EQ((*r.referenceDps)(k), input.rateDps(t));
    }
    EXPECT_EQ(r.channelNames, (std::vector<std::string>{"gyro1", "gyro2", "gyro3"}));
    EXPECT_NE(r.provenance.find("seed 8"), std::string::npos) << r.provenance;
    EXPECT_NE(r.provenance.find(input.describe()), std::string::npos) << r.provenance;
    EXPECT_NE(r.provenance.find("6.2 deg/sqrt(h)"), std::string::npos) << r.provenance;

    // K = round(duration * fs): 123.45 -> 123, 123.7 -> 124.
    const GyroArrayModel array = arrayWithArw({1.0, 1.0}, 100.0, 0.0);
    EXPECT_EQ(simulateArray(spec(array, input, 1.2345, 1)).sampleCount(), 123);
    EXPECT_EQ(simulateArray(spec(array, input, 1.237, 1)).sampleCount(), 124);
}

TEST(ArraySimulator, InitialBiasesAreApplied) {
    constexpr double kFsHz = 100.0;
    const Eigen::Vector3d biasDps(1.5, -2.0, 0.25);
    const Recording r = simulateArray(spec(arrayWithArw({6.2, 6.2, 6.2}, kFsHz, 0.0),
                                           RateProfile::constant(10.0), 100.0, 9, biasDps));
    const double k = static_cast<double>(r.sampleCount());
    for (Eigen::Index i = 0; i < 3; ++i) {
        EXPECT_NEAR(mean(errorOfGyro(r, i)), biasDps(i),
                    5.0 * whiteStdDps(6.2, kFsHz) / std::sqrt(k));
    }
}

TEST(ArraySimulator, InvalidSpecificationsThrow) {
    const GyroArrayModel array = arrayWithArw({1.0, 1.0, 1.0}, 100.0, 10.0);
    const RateProfile input = RateProfile::constant(0.0);
    for (double durationS : {0.0, -1.0, std::nan(""), HUGE_VAL, 0.01, 1e12}) {
        EXPECT_THROW(simulateArray(spec(array, input, durationS, 1)), std::invalid_argument)
            << durationS;
    }
    EXPECT_NO_THROW(simulateArray(spec(array, input, 0.02, 1))); // 2 samples
    EXPECT_THROW(simulateArray(spec(array, input, 1.0, 1, Eigen::Vector2d(0.0, 0.0))),
                 std::invalid_argument);
    EXPECT_THROW(simulateArray(spec(array, input, 1.0, 1, Eigen::Vector4d::Zero())),
                 std::invalid_argument);
    EXPECT_THROW(simulateArray(spec(array, input, 1.0, 1, Eigen::Vector3d(0.0, std::nan(""), 0.0))),
                 std::invalid_argument);
    ArraySimulator simulator(array, input, 1, Eigen::VectorXd());
    EXPECT_THROW(simulator.nextBlock(0), std::invalid_argument);
}

// ---------------------------------------------------------------- scenarios

TEST(Scenarios, NamesAreThePaperTablesAndStatic) {
    EXPECT_EQ(scenarioNames(), (std::vector<std::string>{
                                   "table2-constant", "table3-sine", "table4-turntable-constant",
                                   "table5-turntable-swing", "static", "mixed"}));
}

TEST(Scenarios, AllConstructAndSimulate) {
    for (const std::string& name : scenarioNames()) {
        SCOPED_TRACE(name);
        const Scenario s = scenario(name, 3);
        EXPECT_EQ(s.name, name);
        EXPECT_FALSE(s.description.empty());
        EXPECT_EQ(s.spec.array.gyroCount(), 6);
        EXPECT_EQ(s.spec.seed, 3u);
        const Recording r = simulateArray(s.spec);
        EXPECT_NO_THROW(r.validate());
        EXPECT_EQ(r.gyroCount(), 6);
        EXPECT_EQ(static_cast<double>(r.sampleCount()), std::round(s.spec.durationS * r.fsHz));
    }
}

TEST(Scenarios, MixedIsStillSwingStillHeld) {
    const Scenario mixed = scenario("mixed", 1);
    EXPECT_EQ(mixed.spec.durationS, 120.0);
    EXPECT_EQ(mixed.spec.array.fsHz(), 200.0);
    EXPECT_NEAR(mixed.spec.array.gyro(0).arwDpsPerSqrtHz, 6.2 / 60.0, 1e-15);
    const RateProfile& input = mixed.spec.input;
    EXPECT_EQ(input.rateDps(15.0), 0.0);
    // Swing 40 deg at 0.25 Hz: rate 40 * 2 pi * 0.25 sin(2 pi 0.25 (t - 30)).
    EXPECT_NEAR(input.rateDps(31.0), 20.0 * std::numbers::pi, 1e-12);
    EXPECT_NEAR(input.rateDps(59.999), 0.0, 0.2); // continuous into the still segment
    EXPECT_EQ(input.rateDps(75.0), 0.0);
    EXPECT_EQ(input.rateDps(90.0), 40.0);
    EXPECT_EQ(input.rateDps(119.0), 40.0);
}

TEST(Scenarios, UnknownNameListsTheValidOnes) {
    try {
        scenario("table9", 1);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("table9"), std::string::npos) << message;
        for (const std::string& name : scenarioNames()) {
            EXPECT_NE(message.find(name), std::string::npos) << message;
        }
    }
}

TEST(Scenarios, PaperParameters) {
    const Scenario table2 = scenario("table2-constant", 1);
    EXPECT_EQ(table2.paperQOmegaValues, (std::vector<double>{1e8, 1e4, 1e3, 1e2, 10.0}));
    EXPECT_NEAR(table2.spec.array.gyro(0).arwDpsPerSqrtHz, 0.0833 / 60.0, 1e-15);
    EXPECT_NEAR(table2.spec.array.gyro(5).rrwDpsPerSqrtS, 600.0 / 216000.0, 1e-15);
    EXPECT_EQ(table2.spec.input.rateDps(42.0), 25.0);

    const Scenario table3 = scenario("table3-sine", 1);
    EXPECT_NEAR(table3.spec.input.rateDps(2.0), 50.0 * std::sin(2.0), 1e-12); // 50 sin(t)
    EXPECT_EQ(table3.paperQOmegaValues, (std::vector<double>{1e8, 1e4, 1e3, 1e2}));

    const Scenario table5 = scenario("table5-turntable-swing", 1);
    EXPECT_EQ(table5.spec.array.fsHz(), 200.0);
    EXPECT_NEAR(table5.spec.input.rateDps(1.0), 62.83, 0.005); // 62.8 sin(1.57 t) at its crest
    EXPECT_NEAR(table5.spec.input.rateDps(3.0), -62.83, 0.005);
    EXPECT_EQ(table5.paperQOmegaValues, (std::vector<double>{1e10, 1e8, 1e6, 1e5, 1e4, 1e3}));

    EXPECT_TRUE(scenario("static", 1).paperQOmegaValues.empty());
    EXPECT_EQ(scenario("static", 1).spec.input.rateDps(5.0), 0.0);
}

TEST(Scenarios, TurntableGyrosLookLikeThePapersAdxrs300s) {
    const Scenario s = scenario("table4-turntable-constant", 21);
    const Recording r = simulateArray(s.spec);
    const double k = static_cast<double>(r.sampleCount());
    // ARW 6.2 deg/sqrt(h) at 200 Hz: 1-sigma 1.4614 deg/s (the paper measured 1.4558).
    const double theoryStd = whiteStdDps(6.2, 200.0);
    EXPECT_NEAR(theoryStd, 1.4558, 0.01);
    std::vector<double> means;
    for (Eigen::Index i = 0; i < 6; ++i) {
        const Eigen::VectorXd error = errorOfGyro(r, i);
        EXPECT_NEAR(stddev(error), theoryStd, 5.0 * theoryStd / std::sqrt(2.0 * k));
        means.push_back(mean(error));
    }
    // Fixed biases spread over about +-0.3 deg/s: the gyros' means differ well beyond their
    // standard error (1.46 / sqrt(12000) = 0.013 deg/s).
    const auto [lowest, highest] = std::minmax_element(means.begin(), means.end());
    EXPECT_GT(*highest - *lowest, 0.4);
    EXPECT_LT(*highest - *lowest, 0.7);
}

} // namespace
} // namespace vgyro
