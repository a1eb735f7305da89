#include "core/analysis/allan.hpp"
#include "core/analysis/fused_allan.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/analysis/noise_fit.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/model/units.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/normal_generator.hpp"

#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {
namespace {

// White rate noise of density sigma_n [(deg/s)/sqrt(Hz)]: per-sample std sigma_n sqrt(fs).
Eigen::VectorXd whiteRates(Eigen::Index n, double fsHz, double arwDpsPerSqrtHz,
                           std::uint64_t seed) {
    NormalGenerator normal(seed);
    Eigen::VectorXd rates(n);
    for (double& r : rates) {
        r = arwDpsPerSqrtHz * std::sqrt(fsHz) * normal.next();
    }
    return rates;
}

// A rate random walk of density K [(deg/s)/sqrt(s)]: increments of std K sqrt(T).
Eigen::VectorXd randomWalkRates(Eigen::Index n, double fsHz, double rrwDpsPerSqrtS,
                                std::uint64_t seed) {
    NormalGenerator normal(seed);
    Eigen::VectorXd rates(n);
    double rate = 0.0;
    for (double& r : rates) {
        r = rate;
        rate += rrwDpsPerSqrtS * std::sqrt(1.0 / fsHz) * normal.next();
    }
    return rates;
}

// IEEE 952 textbook overlapping AVAR from cluster means ybar_j = mean(y_j .. y_{j+m-1}):
// 1 / (2 (n - 2m + 1)) sum_j (ybar_{j+m} - ybar_j)^2, as a double loop.
double textbookOverlappingAvar(const Eigen::VectorXd& y, long long m) {
    const auto n = static_cast<long long>(y.size());
    double sum = 0.0;
    for (long long j = 0; j + 2 * m <= n; ++j) {
        double first = 0.0;
        double second = 0.0;
        for (long long i = 0; i < m; ++i) {
            first += y(j + i);
            second += y(j + m + i);
        }
        const double d = (second - first) / static_cast<double>(m);
        sum += d * d;
    }
    return sum / (2.0 * static_cast<double>(n - 2 * m + 1));
}

// Non-overlapping: M = floor(n / m) disjoint cluster means, (M - 1) differences.
double textbookNonOverlappingAvar(const Eigen::VectorXd& y, long long m) {
    const long long clusters = static_cast<long long>(y.size()) / m;
    std::vector<double> means;
    for (long long c = 0; c < clusters; ++c) {
        double sum = 0.0;
        for (long long i = 0; i < m; ++i) {
            sum += y(c * m + i);
        }
        means.push_back(sum / static_cast<double>(m));
    }
    double sum = 0.0;
    for (std::size_t c = 0; c + 1 < means.size(); ++c) {
        sum += (means[c + 1] - means[c]) * (means[c + 1] - means[c]);
    }
    return sum / (2.0 * static_cast<double>(clusters - 1));
}

AllanCurve theoreticalCurve(const std::vector<double>& tausS, double arw, double rrw) {
    AllanCurve curve;
    for (const double tau : tausS) {
        curve.tauS.push_back(tau);
        curve.adevDps.push_back(std::sqrt(arw * arw / tau + rrw * rrw * tau / 3.0));
    }
    return curve;
}

std::vector<double> logTaus(double first, double last, int count) {
    std::vector<double> taus;
    for (int i = 0; i < count; ++i) {
        taus.push_back(first * std::pow(last / first, i / static_cast<double>(count - 1)));
    }
    return taus;
}

template <typename Fn> void expectInvalidArgumentMentioning(Fn&& fn, const std::string& text) {
    try {
        fn();
        FAIL() << "expected std::invalid_argument mentioning '" << text << "'";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
    }
}

// Four gyros with different bias drifts at 50 Hz (ARW 2 deg/sqrt(h), RRW 200 .. 800).
struct ArrayModelForTest {
    GyroArrayModel array{{{2.0 / 60.0, 200.0 / 216000.0},
                          {2.0 / 60.0, 400.0 / 216000.0},
                          {2.0 / 60.0, 600.0 / 216000.0},
                          {2.0 / 60.0, 800.0 / 216000.0}},
                         50.0};
};

TEST(AllanDeviation, PrefixSumEqualsTextbookDoubleLoop) {
    const Eigen::VectorXd y = (whiteRates(301, 10.0, 0.1, 11).array() + 25.0).matrix();
    AllanOptions every;
    for (long long m = 1; m <= maxClusterSize(301); ++m) {
        every.clusterSizes.push_back(m);
    }
    const AllanCurve curve = overlappingAllanDeviation(y, 10.0, every);
    ASSERT_EQ(curve.clusterSize.size(), 150U);
    for (std::size_t i = 0; i < curve.clusterSize.size(); ++i) {
        const double expected = std::sqrt(textbookOverlappingAvar(y, curve.clusterSize[i]));
        EXPECT_NEAR(curve.adevDps[i], expected, 1e-12 * expected) << "m = " << curve.clusterSize[i];
        EXPECT_DOUBLE_EQ(curve.tauS[i], static_cast<double>(curve.clusterSize[i]) / 10.0);
    }
}

// Overlapping AVAR computed independently of the library's angle series: sliding cluster
// sums S_k = y_k + .. + y_{k+m-1} of the raw rates (offset included), updated by
// y_{k+m} - y_k (exact for rates of one sign and magnitude) with Kahan compensation in long
// double, and AVAR = sum_k (S_{k+m} - S_k)^2 / (2 m^2 (n - 2m + 1)).
double slidingSumOverlappingAvar(const Eigen::VectorXd& y, long long m) {
    const auto n = static_cast<long long>(y.size());
    std::vector<long double> clusterSums(static_cast<std::size_t>(n - m + 1));
    long double sum = 0.0L;
    long double compensation = 0.0L;
    const auto add = [&](long double term) {
        const long double corrected = term - compensation;
        const long double next = sum + corrected;
        compensation = (next - sum) - corrected;
        sum = next;
    };
    for (long long i = 0; i < m; ++i) {
        add(static_cast<long double>(y(i)));
    }
    clusterSums[0] = sum - compensation;
    for (long long k = 1; k + m <= n; ++k) {
        add(static_cast<long double>(y(k + m - 1)) - static_cast<long double>(y(k - 1)));
        clusterSums[static_cast<std::size_t>(k)] = sum - compensation;
    }
    long double squares = 0.0L;
    for (long long k = 0; k + 2 * m <= n; ++k) {
        const long double d =
            clusterSums[static_cast<std::size_t>(k + m)] - clusterSums[static_cast<std::size_t>(k)];
        squares += d * d;
    }
    const auto mm = static_cast<long double>(m);
    return static_cast<double>(squares /
                               (2.0L * mm * mm * static_cast<long double>(n - 2 * m + 1)));
}

TEST(AllanDeviation, LargeOffsetOverAMillionSamplesKeepsItsDigits) {
    // 100 deg/s of offset on white noise (0.1 deg/s per sample) and a rate random walk: an
    // angle series of the raw rates would reach 1e6 deg, whose double rounding alone is
    // 1e-10 deg, against second differences of 1e-3 deg at m = 1 (1e-7 of the ADEV). The
    // mean-free angles keep the result to 1e-11 of the independent long double computation.
    const Eigen::Index n = 1'000'000;
    const double fsHz = 100.0;
    const Eigen::VectorXd y =
        (whiteRates(n, fsHz, 0.01, 21) + randomWalkRates(n, fsHz, 0.002, 22)).array() + 100.0;
    AllanOptions options;
    // Both sides of the shared-sweep boundary (2^16) and the largest size.
    options.clusterSizes = {1, 2, 10, 100, 1000, 65536, 65537, 100000, maxClusterSize(n)};
    const AllanCurve curve = overlappingAllanDeviation(y, fsHz, options);
    ASSERT_EQ(curve.clusterSize.size(), options.clusterSizes.size());
    for (std::size_t i = 0; i < curve.clusterSize.size(); ++i) {
        const double expected = std::sqrt(slidingSumOverlappingAvar(y, curve.clusterSize[i]));
        EXPECT_NEAR(curve.adevDps[i], expected, 1e-11 * expected) << "m = " << curve.clusterSize[i];
    }
}

TEST(AllanDeviation, RecordingCurvesAreThoseOfEachChannelAndOfTheMean) {
    // The one-pass recording path against the single-channel function on each row and on
    // the column means (the mean channel is summed in a different order: 1e-13).
    const GyroArrayModel array = GyroArrayModel::identical(3, 50.0, 2.0, 300.0);
    const Recording recording = simulateArray({array, RateProfile::constant(40.0), 400.0, 4, {}});
    const std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording);
    ASSERT_EQ(curves.size(), 4U);
    for (std::size_t c = 0; c < curves.size(); ++c) {
        const Eigen::VectorXd rates =
            c < 3 ? Eigen::VectorXd(recording.ratesDps.row(static_cast<Eigen::Index>(c)))
                  : Eigen::VectorXd(recording.ratesDps.colwise().mean());
        const AllanCurve expected = overlappingAllanDeviation(rates, recording.fsHz);
        ASSERT_EQ(curves[c].curve.adevDps.size(), expected.adevDps.size());
        for (std::size_t i = 0; i < expected.adevDps.size(); ++i) {
            EXPECT_NEAR(curves[c].curve.adevDps[i], expected.adevDps[i],
                        1e-13 * expected.adevDps[i])
                << curves[c].label << ", m = " << expected.clusterSize[i];
            EXPECT_EQ(curves[c].curve.edf[i], expected.edf[i]);
        }
    }
}

TEST(AllanDeviation, RecordingCurvesOnEveryThreadEqualTheTextbookDoubleLoop) {
    // Five gyros and their mean: six channels, shared out over the threads of the recording
    // path, each against the O(n m) textbook loop on its own rates at every cluster size.
    const GyroArrayModel array = GyroArrayModel::identical(5, 20.0, 3.0, 500.0);
    const Recording recording = simulateArray({array, RateProfile::constant(-7.5), 16.0, 8, {}});
    ASSERT_EQ(recording.sampleCount(), 320);
    AllanOptions every;
    for (long long m = 1; m <= maxClusterSize(recording.sampleCount()); ++m) {
        every.clusterSizes.push_back(m);
    }
    const std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording, every);
    ASSERT_EQ(curves.size(), 6U);
    for (std::size_t c = 0; c < curves.size(); ++c) {
        Eigen::VectorXd rates(recording.sampleCount());
        for (Eigen::Index k = 0; k < recording.sampleCount(); ++k) {
            double sum = 0.0;
            for (Eigen::Index g = 0; g < 5; ++g) {
                sum += recording.ratesDps(g, k);
            }
            rates(k) = c < 5 ? recording.ratesDps(static_cast<Eigen::Index>(c), k) : sum / 5.0;
        }
        EXPECT_EQ(curves[c].label, c < 5 ? recording.channelLabel(static_cast<int>(c))
                                         : std::string("mean of gyros"));
        ASSERT_EQ(curves[c].curve.clusterSize.size(), every.clusterSizes.size());
        for (std::size_t i = 0; i < every.clusterSizes.size(); ++i) {
            const double expected =
                std::sqrt(textbookOverlappingAvar(rates, every.clusterSizes[i]));
            EXPECT_NEAR(curves[c].curve.adevDps[i], expected, 1e-12 * expected)
                << curves[c].label << ", m = " << every.clusterSizes[i];
        }
    }
}

TEST(AllanDeviation, NonOverlappingEqualsHandLoop) {
    const Eigen::VectorXd y = whiteRates(257, 4.0, 0.3, 12) + randomWalkRates(257, 4.0, 0.05, 13);
    AllanOptions options;
    options.pointsPerDecade = 20;
    const AllanCurve curve = nonOverlappingAllanDeviation(y, 4.0, options);
    ASSERT_GT(curve.clusterSize.size(), 10U);
    for (std::size_t i = 0; i < curve.clusterSize.size(); ++i) {
        const long long m = curve.clusterSize[i];
        const double expected = std::sqrt(textbookNonOverlappingAvar(y, m));
        EXPECT_NEAR(curve.adevDps[i], expected, 1e-12 * expected) << "m = " << m;
        EXPECT_DOUBLE_EQ(curve.edf[i], static_cast<double>(257 / m - 1));
    }
}

TEST(AllanDeviation, LogSpacedClusterSizesAreRoundedPowersOfTen) {
    const std::vector<long long> expected = {1,  2,  3,  4,  5,  6,   8,   10,  13,  16,  20,  25,
                                             32, 40, 50, 63, 79, 100, 126, 158, 200, 251, 316, 398};
    EXPECT_EQ(allanClusterSizes(1001, 1.0, {}), expected); // max m = 500
}

TEST(AllanDeviation, ExplicitTausBecomeRoundedClusterSizes) {
    AllanOptions options;
    options.tausS = {1.0, 0.1, 0.26, 1.0};
    EXPECT_EQ(allanClusterSizes(101, 10.0, options), (std::vector<long long>{1, 3, 10}));
    options.tausS = {5.1}; // m = 51 > (101 - 1) / 2
    expectInvalidArgumentMentioning([&] { allanClusterSizes(101, 10.0, options); }, "tau = 5.1");
    options.tausS = {0.01}; // m = 0
    EXPECT_THROW(allanClusterSizes(101, 10.0, options), std::invalid_argument);
    options.tausS.clear();
    options.clusterSizes = {0};
    expectInvalidArgumentMentioning([&] { allanClusterSizes(101, 10.0, options); },
                                    "cluster size 0");
}

TEST(AllanDeviation, ShortOrConstantRecordsGiveClearErrors) {
    expectInvalidArgumentMentioning(
        [] { overlappingAllanDeviation(Eigen::Vector2d(1.0, 2.0), 10.0); },
        "recording too short for an Allan deviation (need at least 3 samples");
    expectInvalidArgumentMentioning(
        [] { overlappingAllanDeviation(Eigen::VectorXd::Constant(1000, 3.5), 10.0); }, "constant");
    Eigen::VectorXd withNaN = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
    withNaN(4) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(overlappingAllanDeviation(withNaN, 10.0), std::invalid_argument);
    EXPECT_THROW(overlappingAllanDeviation(Eigen::VectorXd::LinSpaced(10, 0.0, 1.0), 0.0),
                 std::invalid_argument);
}

TEST(AllanDeviation, WhiteNoiseHasSlopeMinusHalfAndGivesItsArw) {
    const double fsHz = 100.0;
    const double arwDpsPerSqrtHz = units::arwToDpsPerSqrtHz(6.2);
    const AllanCurve curve =
        overlappingAllanDeviation(whiteRates(200000, fsHz, arwDpsPerSqrtHz, 1), fsHz);
    // Theory: AVAR = sigma_n^2 / tau for sampled white rate noise.
    for (std::size_t i = 0; i < curve.tauS.size() && curve.tauS[i] <= 10.0; ++i) {
        EXPECT_NEAR(curve.adevDps[i] * std::sqrt(curve.tauS[i]) / arwDpsPerSqrtHz, 1.0, 0.03)
            << "tau = " << curve.tauS[i];
    }
    // Free least-squares slope of log ADEV against log tau over 0.01 .. 10 s.
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, count = 0.0;
    for (std::size_t i = 0; i < curve.tauS.size() && curve.tauS[i] <= 10.0; ++i) {
        const double x = std::log(curve.tauS[i]);
        const double y = std::log(curve.adevDps[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        count += 1.0;
    }
    EXPECT_NEAR((count * sxy - sx * sy) / (count * sxx - sx * sx), -0.5, 0.01);
    const NoiseFit fit = fitNoise(curve);
    ASSERT_TRUE(fit.arw);
    EXPECT_NEAR(fit.arw->arwDegPerSqrtHour, 6.2, 0.03 * 6.2);
    EXPECT_NEAR(fit.arw->arwDpsPerSqrtHz, arwDpsPerSqrtHz, 0.03 * arwDpsPerSqrtHz);
    EXPECT_LE(fit.arw->region.minTauS, 0.01 + 1e-12);
    EXPECT_GE(fit.arw->region.maxTauS, 10.0);
}

TEST(AllanDeviation, RateRandomWalkHasSlopePlusHalfAndGivesItsRrw) {
    const double fsHz = 10.0;
    const double rrwDpsPerSqrtS = units::rrwToDpsPerSqrtS(100.0);
    const AllanCurve curve =
        overlappingAllanDeviation(randomWalkRates(200000, fsHz, rrwDpsPerSqrtS, 2), fsHz);
    // Theory: AVAR = K^2 tau / 3 (continuous; the sampled walk adds 1 / (2 m^2)).
    for (std::size_t i = 0; i < curve.tauS.size() && curve.tauS[i] <= 100.0; ++i) {
        const double theory = rrwDpsPerSqrtS * std::sqrt(curve.tauS[i] / 3.0);
        EXPECT_NEAR(curve.adevDps[i] / theory, 1.0, 0.25) << "tau = " << curve.tauS[i];
    }
    NoiseFitOptions options;
    options.sampleCount = 200000;
    const NoiseFit fit = fitNoise(curve, options);
    ASSERT_TRUE(fit.rrw);
    EXPECT_NEAR(fit.rrw->rrwDegPerHourPerSqrtHour, 100.0, 10.0);
    EXPECT_NEAR(fit.rrw->rrwDpsPerSqrtS, rrwDpsPerSqrtS, 0.1 * rrwDpsPerSqrtS);
    EXPECT_FALSE(fit.arw); // no -1/2 region in a pure random walk
    // The stated uncertainty covers the actual error (3 sigma), and is not absurdly wide:
    // the long taus of 20000 s of data leave a few to some tens of degrees of freedom.
    ASSERT_TRUE(fit.rrw->relativeUncertainty);
    const double sigma = *fit.rrw->relativeUncertainty;
    EXPECT_GT(sigma, 0.01);
    EXPECT_LT(sigma, 0.5);
    EXPECT_LE(std::abs(fit.rrw->rrwDpsPerSqrtS / rrwDpsPerSqrtS - 1.0), 3.0 * sigma);
}

TEST(AllanDeviation, SimulatedArrayGivesBothArwAndRrw) {
    // Crossover N sqrt(3) / K = 3.1 s: white region below ~0.3 s, random walk above ~30 s.
    const double arw = 0.5;
    const double rrw = 1000.0;
    const GyroArrayModel array = GyroArrayModel::identical(2, 20.0, arw, rrw);
    const Recording recording = simulateArray({array, RateProfile::constant(10.0), 20000.0, 3, {}});
    const std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording);
    ASSERT_EQ(curves.size(), 3U);
    EXPECT_EQ(curves[2].label, "mean of gyros");
    for (std::size_t c = 0; c < 2; ++c) {
        const NoiseFit fit = fitNoise(curves[c].curve);
        ASSERT_TRUE(fit.arw && fit.rrw) << curves[c].label;
        EXPECT_NEAR(fit.arw->arwDegPerSqrtHour, arw, 0.05 * arw) << curves[c].label;
        EXPECT_NEAR(fit.rrw->rrwDegPerHourPerSqrtHour, rrw, 0.2 * rrw) << curves[c].label;
        // Theory: slope 0.5 (r - 1) / (r + 1), r = (tau / 3.1 s)^2, is within the default
        // 0.15 of -1/2 up to tau = 1.3 s and of +1/2 from 7.4 s; one grid step (x1.26) slack.
        EXPECT_LT(fit.arw->region.maxTauS, 1.3 * 1.26);
        EXPECT_GT(fit.rrw->region.minTauS, 7.4 / 1.26);
    }
    // The plain mean of 2 independent gyros: both densities / sqrt(2).
    const NoiseFit mean = fitNoise(curves[2].curve);
    ASSERT_TRUE(mean.arw);
    EXPECT_NEAR(mean.arw->arwDegPerSqrtHour, arw / std::sqrt(2.0), 0.05 * arw / std::sqrt(2.0));
}

TEST(FusedAllan, MeanOfIndependentWhiteGyrosIsLowerBySqrtN) {
    // White rate noise only: ADEV(tau) = sigma_n / sqrt(tau) per gyro, and the plain mean of
    // N independent gyros has sigma_n / sqrt(N) (theory). Within 5 % where EDF > 400.
    const int n = 4;
    const double arwDegPerSqrtHour = 1.5;
    const double sigmaN = arwDegPerSqrtHour / 60.0;
    const GyroArrayModel array = GyroArrayModel::identical(n, 100.0, arwDegPerSqrtHour, 0.0);
    const Recording recording = simulateArray({array, RateProfile::constant(0.0), 2000.0, 5, {}});
    const std::vector<ChannelAllanCurve> curves =
        fusedAllanCurves(recording, array, 1e3, FilterOptions{});
    ASSERT_EQ(curves.size(), static_cast<std::size_t>(n + 3));
    EXPECT_EQ(curves[n].label, "mean of gyros");
    EXPECT_EQ(curves[n + 1].label, "direct");
    EXPECT_EQ(curves[n + 2].label, "differencing");
    const AllanCurve& mean = curves[static_cast<std::size_t>(n)].curve;
    int checked = 0;
    for (std::size_t i = 0; i < mean.tauS.size(); ++i) {
        if (mean.edf[i] < 400.0) {
            continue;
        }
        ++checked;
        const double gyroTheory = sigmaN / std::sqrt(mean.tauS[i]);
        for (int g = 0; g < n; ++g) {
            EXPECT_NEAR(curves[static_cast<std::size_t>(g)].curve.adevDps[i], gyroTheory,
                        0.05 * gyroTheory);
        }
        const double meanTheory = gyroTheory / std::sqrt(static_cast<double>(n));
        EXPECT_NEAR(mean.adevDps[i], meanTheory, 0.05 * meanTheory) << "tau " << mean.tauS[i];
    }
    EXPECT_GT(checked, 20);
}

TEST(FusedAllan, EachModelsCurveIsThatOfItsOwnOutput) {
    // The two models run on two threads: each curve must be the one of that model's output
    // alone, to the bit, and the textbook loop's on a short record.
    const GyroArrayModel array = GyroArrayModel::identical(3, 25.0, 2.0, 300.0);
    const Recording recording = simulateArray({array, RateProfile::constant(0.0), 24.0, 9, {}});
    AllanOptions every;
    for (long long m = 1; m <= maxClusterSize(recording.sampleCount()); ++m) {
        every.clusterSizes.push_back(m);
    }
    std::vector<ChannelAllanCurve> curves;
    appendFusedAllanCurves(curves, recording, array, 1e3, FilterOptions{}, every);
    ASSERT_EQ(curves.size(), 2U);
    DirectFilter direct(array, 1e3, FilterOptions{});
    DifferencingFilter differencing(array, FilterOptions{});
    const std::vector<Eigen::VectorXd> outputs = {runFilter(direct, recording),
                                                  runFilter(differencing, recording)};
    for (std::size_t c = 0; c < 2; ++c) {
        EXPECT_EQ(curves[c].curve.adevDps,
                  overlappingAllanDeviation(outputs[c], recording.fsHz, every).adevDps);
        for (std::size_t i = 0; i < every.clusterSizes.size(); ++i) {
            const double expected =
                std::sqrt(textbookOverlappingAvar(outputs[c], every.clusterSizes[i]));
            EXPECT_NEAR(curves[c].curve.adevDps[i], expected, 1e-12 * expected)
                << curves[c].label << ", m = " << every.clusterSizes[i];
        }
    }
}

TEST(FusedAllan, FusedOutputsAreBelowEveryGyroAtLongTau) {
    // Different bias drifts: at long tau each gyro's ADEV rises on its RRW (+1/2 line), the
    // fused outputs carry only the part of the drift the models cannot remove.
    const ArrayModelForTest spec;
    const Recording recording =
        simulateArray({spec.array, RateProfile::constant(0.0), 4000.0, 6, {}});
    const std::vector<ChannelAllanCurve> curves =
        fusedAllanCurves(recording, spec.array, 1e3, FilterOptions{});
    ASSERT_EQ(curves.size(), 7U);
    const AllanCurve& direct = curves[5].curve;
    const AllanCurve& differencing = curves[6].curve;
    int checked = 0;
    for (std::size_t i = 0; i < direct.tauS.size(); ++i) {
        if (direct.tauS[i] < 50.0 || direct.edf[i] < 10.0) {
            continue;
        }
        ++checked;
        for (int g = 0; g < 4; ++g) {
            const double gyroAdev = curves[static_cast<std::size_t>(g)].curve.adevDps[i];
            EXPECT_LT(direct.adevDps[i], gyroAdev) << "tau " << direct.tauS[i];
            EXPECT_LT(differencing.adevDps[i], gyroAdev) << "tau " << direct.tauS[i];
        }
    }
    EXPECT_GT(checked, 3);
}

TEST(FusedAllan, IdentifiedArrayModelGivesTheSimulatedNoiseBack) {
    const ArrayModelForTest spec;
    const Recording recording =
        simulateArray({spec.array, RateProfile::constant(0.0), 20000.0, 7, {}});
    const std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording);
    const GyroArrayModel identified = identifiedArrayModel(recording, curves);
    ASSERT_EQ(identified.gyroCount(), 4);
    for (int g = 0; g < 4; ++g) {
        const GyroNoise& truth = spec.array.gyro(g);
        EXPECT_NEAR(identified.gyro(g).arwDpsPerSqrtHz, truth.arwDpsPerSqrtHz,
                    0.05 * truth.arwDpsPerSqrtHz);
        EXPECT_NEAR(identified.gyro(g).rrwDpsPerSqrtS, truth.rrwDpsPerSqrtS,
                    0.25 * truth.rrwDpsPerSqrtS);
    }
    // White noise only has no +1/2 region: the error names the gyro.
    const GyroArrayModel white = GyroArrayModel::identical(2, 50.0, 2.0, 0.0);
    const Recording flat = simulateArray({white, RateProfile::constant(0.0), 200.0, 8, {}});
    expectInvalidArgumentMentioning([&] { identifiedArrayModel(flat, recordingAllanCurves(flat)); },
                                    "gyro1 has no +1/2");
}

TEST(NoiseFit, TheoreticalCurveGivesItsTermsAndBiasInstability) {
    const double arw = 0.02;
    const double rrw = 0.002;
    const NoiseFit fit = fitNoise(theoreticalCurve(logTaus(1e-3, 1e6, 91), arw, rrw));
    ASSERT_TRUE(fit.arw && fit.rrw && fit.biasInstability);
    EXPECT_NEAR(fit.arw->arwDpsPerSqrtHz, arw, 0.02 * arw);
    EXPECT_NEAR(fit.rrw->rrwDpsPerSqrtS, rrw, 0.02 * rrw);
    // Minimum of sqrt(N^2 / tau + K^2 tau / 3) at tau = sqrt(3) N / K, value sqrt(2 N K / sqrt 3).
    const double minimumDps = std::sqrt(2.0 * arw * rrw / std::sqrt(3.0));
    // On a 10-per-decade grid tau is within x10^0.05 of the minimum: at most 0.33 % above it.
    EXPECT_NEAR(fit.biasInstability->biasInstabilityDps, minimumDps / 0.664,
                4e-3 * minimumDps / 0.664);
    EXPECT_NEAR(fit.biasInstability->biasInstabilityDegPerHour,
                3600.0 * fit.biasInstability->biasInstabilityDps, 1e-9);
    EXPECT_NEAR(fit.biasInstability->tauAtMinimumS, std::sqrt(3.0) * arw / rrw,
                0.15 * std::sqrt(3.0) * arw / rrw);
}

TEST(NoiseFit, CallerRegionsOverrideTheSearch) {
    // A pure -1/2 line: any region reads back N exactly; the +1/2 line forced on it reads
    // sigma(3 s) of a +1/2 line through the points, i.e. N / sqrt(tau) * sqrt(3 / tau) at tau.
    const double arw = 0.1;
    const AllanCurve curve = theoreticalCurve(logTaus(0.1, 100.0, 31), arw, 0.0);
    NoiseFitOptions options;
    options.arwRegion = TauBounds{0.99, 10.01};
    options.rrwRegion = TauBounds{9.99, 15.9}; // tau = 10, 12.6, 15.8
    const NoiseFit fit = fitNoise(curve, options);
    ASSERT_TRUE(fit.arw && fit.rrw);
    EXPECT_NEAR(fit.arw->arwDpsPerSqrtHz, arw, 1e-12);
    EXPECT_NEAR(fit.arw->region.minTauS, 1.0, 1e-9);
    EXPECT_NEAR(fit.arw->region.maxTauS, 10.0, 1e-9);
    EXPECT_EQ(fit.arw->region.pointCount, 11U);
    // Mean of ln(N / sqrt(tau)) - 1/2 ln(tau / 3): K = N sqrt(3) / geometric mean of tau.
    EXPECT_EQ(fit.rrw->region.pointCount, 3U);
    EXPECT_NEAR(fit.rrw->rrwDpsPerSqrtS, arw * std::sqrt(3.0) / std::pow(10.0, 1.1), 1e-12);
    EXPECT_FALSE(fit.rrw->relativeUncertainty); // the curve carries no EDF
    EXPECT_FALSE(fit.biasInstability);          // monotonic: no interior minimum
    options.rrwRegion = TauBounds{9.99, 12.7};
    expectInvalidArgumentMentioning([&] { fitNoise(curve, options); }, "needs at least 3");
    options.rrwRegion = TauBounds{200.0, 300.0};
    expectInvalidArgumentMentioning([&] { fitNoise(curve, options); }, "no curve point");
}

TEST(NoiseFit, RrwUncertaintyFollowsTheDegreesOfFreedom) {
    // ln ADEV = 1/2 ln AVAR, var(ln AVAR) = 2 / edf: sigma(ln ADEV) = 1 / sqrt(2 edf).
    AllanCurve curve = theoreticalCurve(logTaus(1e-3, 1e6, 91), 0.02, 0.002);
    curve.edf.assign(curve.tauS.size(), 50.0);
    const NoiseFit fit = fitNoise(curve);
    ASSERT_TRUE(fit.rrw && fit.rrw->relativeUncertainty);
    EXPECT_NEAR(*fit.rrw->relativeUncertainty, 0.1, 1e-12);
}

TEST(NoiseFit, TooShortARecordForRrwSaysHowLongItMustBe) {
    // N = 0.02, K = 0.002: crossover sqrt(3) N / K = 17.3 s. The local slope of
    // sqrt(N^2/tau + K^2 tau/3) reaches 1/2 - 0.15 where K^2 tau/3 = (0.85/0.15) N^2/tau,
    // i.e. at sqrt(0.85/0.15) x 17.3 s = 41.2 s; 3 points at 10 per decade end at
    // 41.2 x 10^0.2 s, and the longest cluster is about half the record.
    const double arw = 0.02;
    const double rrw = 0.002;
    const double slopeStartS = std::sqrt(0.85 / 0.15) * std::sqrt(3.0) * arw / rrw;
    const double neededS = 2.0 * slopeStartS * std::pow(10.0, 0.2);
    const NoiseFit shortFit = fitNoise(theoreticalCurve(logTaus(1e-2, 30.0, 36), arw, rrw));
    EXPECT_FALSE(shortFit.rrw);
    ASSERT_TRUE(shortFit.rrwRecordNeededS);
    // K comes from the last point's rise above the fitted ARW line, whose region the RRW
    // term already bends a little: within 2 %.
    EXPECT_NEAR(*shortFit.rrwRecordNeededS, neededS, 0.02 * neededS);
    EXPECT_NE(shortFit.rrwMissingReason.find("record too short for RRW: need about 0.036 h"),
              std::string::npos)
        << shortFit.rrwMissingReason;
    // A curve reaching about half that record (same spacing) has the 3 points.
    const NoiseFit longFit =
        fitNoise(theoreticalCurve(logTaus(1e-2, 1e-2 * std::pow(10.0, 4.2), 43), arw, rrw));
    ASSERT_TRUE(longFit.rrw);
    EXPECT_GE(longFit.rrw->region.pointCount, 3U);
    EXPECT_GE(1e-2 * std::pow(10.0, 4.2), 0.5 * neededS * 0.99);
    // Long enough, but the long-tau points scatter (x1.3, x1, x0.77 in turn: the central
    // slopes are off +1/2 by -1.1, +0.57, +0.57) so that no 3 consecutive local slopes are
    // within 0.15 of +1/2: not "too short", and no length is claimed.
    AllanCurve scattered =
        theoreticalCurve(logTaus(1e-2, 1e-2 * std::pow(10.0, 4.2), 43), arw, rrw);
    for (std::size_t i = 0; i < scattered.tauS.size(); ++i) {
        if (scattered.tauS[i] > 30.0) {
            scattered.adevDps[i] *= std::array<double, 3>{1.3, 1.0, 0.77}[i % 3];
        }
    }
    const NoiseFit scatteredFit = fitNoise(scattered);
    EXPECT_FALSE(scatteredFit.rrw);
    EXPECT_FALSE(scatteredFit.rrwRecordNeededS);
    EXPECT_NE(scatteredFit.rrwMissingReason.find("the long-tau points scatter"), std::string::npos)
        << scatteredFit.rrwMissingReason;
}

TEST(NoiseFit, BiasInstabilityIsAnUpperBoundWithoutAFlatRegion) {
    // ARW and RRW only: the minimum is where the lines cross, no flicker floor.
    const NoiseFit crossing = fitNoise(theoreticalCurve(logTaus(1e-3, 1e6, 91), 0.02, 0.002));
    ASSERT_TRUE(crossing.biasInstability);
    EXPECT_TRUE(crossing.biasInstability->upperBound);
    // A flicker floor 0.664 B (B = 0.05) well above the crossing's minimum (0.0068): flat
    // over decades, so B is estimated, not bounded.
    AllanCurve floor = theoreticalCurve(logTaus(1e-3, 1e6, 91), 0.02, 0.002);
    for (double& adev : floor.adevDps) {
        adev = std::sqrt(adev * adev + std::pow(0.664 * 0.05, 2));
    }
    const NoiseFit flat = fitNoise(floor);
    ASSERT_TRUE(flat.biasInstability);
    EXPECT_FALSE(flat.biasInstability->upperBound);
    // min over tau of sqrt(N^2/tau + K^2 tau/3 + F^2) = sqrt(2 N K / sqrt(3) + F^2), read
    // on the 10-per-decade grid (within 0.4 %).
    const double floorMinimum =
        std::sqrt(2.0 * 0.02 * 0.002 / std::sqrt(3.0) + std::pow(0.664 * 0.05, 2));
    EXPECT_NEAR(flat.biasInstability->biasInstabilityDps, floorMinimum / 0.664,
                4e-3 * floorMinimum / 0.664);
}

TEST(NoiseFit, ZeroAdevIsRejectedNotLogged) {
    AllanCurve curve = theoreticalCurve({1.0, 2.0, 4.0}, 0.1, 0.0);
    curve.adevDps[1] = 0.0;
    expectInvalidArgumentMentioning([&] { fitNoise(curve); }, "ADEV at point 2 is 0");
}

TEST(AllanConfidence, ChiSquareQuantileMatchesClosedForms) {
    // dof 2 is the exponential distribution with mean 2: x_p = -2 ln(1 - p).
    for (const double p : {0.01, 0.1587, 0.5, 0.8413, 0.99}) {
        EXPECT_NEAR(chiSquareQuantile(p, 2.0), -2.0 * std::log(1.0 - p), 1e-10);
    }
    // dof 1: x_p = z^2 with P(|Z| < z) = p; P(|Z| < 1) = 0.682689492137086.
    EXPECT_NEAR(chiSquareQuantile(0.682689492137086, 1.0), 1.0, 1e-9);
    // Large dof: Wilson-Hilferty is accurate to ~1e-4 relative here.
    const double dof = 1000.0;
    const double wilsonHilferty =
        dof * std::pow(1.0 - 2.0 / (9.0 * dof) + std::sqrt(2.0 / (9.0 * dof)), 3.0);
    EXPECT_NEAR(chiSquareQuantile(0.841344746068543, dof), wilsonHilferty, 1e-3 * dof);
    EXPECT_THROW(chiSquareQuantile(0.0, 3.0), std::invalid_argument);
    EXPECT_THROW(chiSquareQuantile(0.5, 0.0), std::invalid_argument);
}

TEST(AllanConfidence, EdfFollowsSp1065Table5) {
    // N = n + 1 = 1001 phase points, m = 10.
    const double whiteFm = (3.0 * 1000.0 / 20.0 - 2.0 * 999.0 / 1001.0) * 400.0 / 405.0;
    EXPECT_NEAR(overlappingAllanEdf(1000, 10, AllanConfidenceNoise::WhiteFm), whiteFm, 1e-9);
    const double rwFm = 999.0 / 10.0 * (1000.0 * 1000.0 - 30.0 * 1000.0 + 400.0) / (998.0 * 998.0);
    EXPECT_NEAR(overlappingAllanEdf(1000, 10, AllanConfidenceNoise::RandomWalkFm), rwFm, 1e-9);
    EXPECT_THROW(overlappingAllanEdf(1000, 500, AllanConfidenceNoise::WhiteFm),
                 std::invalid_argument);
}

TEST(AllanConfidence, BoundsBracketTheEstimateAndShrinkWithLength) {
    AllanOptions options;
    options.clusterSizes = {1, 10, 100};
    const AllanCurve shortCurve =
        overlappingAllanDeviation(whiteRates(2000, 10.0, 0.1, 5), 10.0, options);
    const AllanCurve longCurve =
        overlappingAllanDeviation(whiteRates(20000, 10.0, 0.1, 5), 10.0, options);
    for (std::size_t i = 0; i < 3; ++i) {
        for (const AllanCurve* c : {&shortCurve, &longCurve}) {
            EXPECT_LT(c->lowerDps[i], c->adevDps[i]);
            EXPECT_GT(c->upperDps[i], c->adevDps[i]);
        }
        EXPECT_GT(longCurve.edf[i], 9.0 * shortCurve.edf[i]);
        EXPECT_LT(longCurve.upperDps[i] / longCurve.lowerDps[i],
                  shortCurve.upperDps[i] / shortCurve.lowerDps[i]);
    }
    // With many degrees of freedom the 1-sigma half-width is about 1 / sqrt(2 edf).
    const double relativeHalfWidth =
        0.5 * (longCurve.upperDps[0] - longCurve.lowerDps[0]) / longCurve.adevDps[0];
    EXPECT_NEAR(relativeHalfWidth, 1.0 / std::sqrt(2.0 * longCurve.edf[0]),
                0.05 / std::sqrt(2.0 * longCurve.edf[0]));
}

TEST(ArwCorrelation, CorrelatedArrayGivesItsCorrelationBack) {
    const int gyros = 4;
    Eigen::MatrixXd rho = Eigen::MatrixXd::Constant(gyros, gyros, 0.5);
    rho.diagonal().setOnes();
    std::vector<GyroNoise> noise(static_cast<std::size_t>(gyros),
                                 {units::arwToDpsPerSqrtHz(6.2), units::rrwToDpsPerSqrtS(600.0)});
    const GyroArrayModel array(noise, 50.0, rho);
    const Recording recording = simulateArray({array, RateProfile::constant(0.0), 2000.0, 9, {}});
    const Eigen::MatrixXd estimate = arwCorrelation(recording);
    // Sample correlation std ~ (1 - rho^2) / sqrt(n) = 0.0024 at n = 100000.
    EXPECT_LT((estimate - rho).cwiseAbs().maxCoeff(), 0.015);
    EXPECT_EQ(estimate, estimate.transpose());
}

// The correlation of the first differences by a plain two-pass sum in long double (64-bit
// mantissa): the mean of the differences, then the centred products.
Eigen::MatrixXd twoPassDifferenceCorrelation(const Eigen::MatrixXd& rates) {
    const Eigen::Index gyros = rates.rows();
    const Eigen::Index count = rates.cols() - 1;
    const auto difference = [&](Eigen::Index i, Eigen::Index t) {
        return static_cast<long double>(rates(i, t + 1)) - static_cast<long double>(rates(i, t));
    };
    std::vector<long double> mean(static_cast<std::size_t>(gyros), 0.0L);
    for (Eigen::Index i = 0; i < gyros; ++i) {
        for (Eigen::Index t = 0; t < count; ++t) {
            mean[static_cast<std::size_t>(i)] += difference(i, t);
        }
        mean[static_cast<std::size_t>(i)] /= static_cast<long double>(count);
    }
    std::vector<long double> scatter(static_cast<std::size_t>(gyros * gyros), 0.0L);
    for (Eigen::Index t = 0; t < count; ++t) {
        for (Eigen::Index i = 0; i < gyros; ++i) {
            const long double di = difference(i, t) - mean[static_cast<std::size_t>(i)];
            for (Eigen::Index j = 0; j < gyros; ++j) {
                scatter[static_cast<std::size_t>(i * gyros + j)] +=
                    di * (difference(j, t) - mean[static_cast<std::size_t>(j)]);
            }
        }
    }
    Eigen::MatrixXd correlation(gyros, gyros);
    for (Eigen::Index i = 0; i < gyros; ++i) {
        for (Eigen::Index j = 0; j < gyros; ++j) {
            const auto at = [&](Eigen::Index a, Eigen::Index b) {
                return scatter[static_cast<std::size_t>(a * gyros + b)];
            };
            correlation(i, j) = static_cast<double>(at(i, j) / std::sqrt(at(i, i) * at(j, j)));
        }
    }
    return correlation;
}

TEST(ArwCorrelation, StreamedSumsMatchATwoPassLongDoubleReference) {
    // Unequal correlations 0.9^|i - j|, a large rate offset (250 deg/s) and a strong RRW drift,
    // 210,000 samples: 103 blocks of differences, the last one partial.
    const int gyros = 6;
    Eigen::MatrixXd rho(gyros, gyros);
    for (int i = 0; i < gyros; ++i) {
        for (int j = 0; j < gyros; ++j) {
            rho(i, j) = std::pow(0.9, std::abs(i - j));
        }
    }
    std::vector<GyroNoise> noise;
    for (int i = 0; i < gyros; ++i) {
        noise.push_back({units::arwToDpsPerSqrtHz(4.0 + i), units::rrwToDpsPerSqrtS(3000.0)});
    }
    const GyroArrayModel array(noise, 100.0, rho);
    const Recording recording =
        simulateArray({array, RateProfile::constant(250.0), 2100.0, 21, {}});
    const Eigen::MatrixXd estimate = arwCorrelation(recording);
    const Eigen::MatrixXd reference = twoPassDifferenceCorrelation(recording.ratesDps);
    // Each sum entry is off by at most (2048 + log2(103) + 4) roundings of sum |d_i d_j| <=
    // |d_i| |d_j| (Cauchy-Schwarz), and the correlation by at most twice that relative to 1;
    // the long-double reference's own error is 2^11 times smaller per rounding.
    const double tolerance =
        2.0 * (2048.0 + 7.0 + 4.0) * std::numeric_limits<double>::epsilon() / 2.0;
    EXPECT_LE((estimate - reference).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LT((estimate - rho).cwiseAbs().maxCoeff(), 0.01); // and it is the model's correlation
}

TEST(ArwCorrelation, IdenticalChannelsAreNotPositiveDefinite) {
    Recording recording;
    recording.fsHz = 10.0;
    const Eigen::VectorXd y = whiteRates(100, 10.0, 0.1, 8);
    recording.ratesDps.resize(2, 100);
    recording.ratesDps.row(0) = y.transpose();
    recording.ratesDps.row(1) = y.transpose();
    recording.timeS = Recording::uniformTimeS(100, 10.0);
    expectInvalidArgumentMentioning([&] { arwCorrelation(recording); }, "positive definite");
    recording.ratesDps.row(1).setConstant(2.0);
    expectInvalidArgumentMentioning([&] { arwCorrelation(recording); }, "channel 2");
}

} // namespace
} // namespace vgyro
