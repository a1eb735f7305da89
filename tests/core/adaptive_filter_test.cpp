// Tests of the adaptive direct model (docs/adaptive-model.md): the segment targets on
// the mixed preset against the two fixed models (the best fixed q_omega found here by a grid
// search over DirectFilter), the theory limit (a one-model bank is the direct model), and the
// streaming properties: causal, deterministic, reset, the same bits for any block split.

#include "core/filters/adaptive_direct_filter.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/model/gyro_array.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "core/sim/scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {
namespace {

// ---------------------------------------------------------------- segment statistics

constexpr double kSettleS = 1.0; // statistics skip 1 s after each change (the rule)

// Sample ranges [first, end) of the mixed preset's segments, each without its first second.
struct SampleRange {
    Eigen::Index first;
    Eigen::Index end;
};

std::vector<SampleRange> settledSegments(const Scenario& mixed) {
    const auto& starts = std::get<rate::Segments>(mixed.spec.input.kind()).startTimesS;
    const double fsHz = mixed.spec.array.fsHz();
    std::vector<SampleRange> ranges;
    for (std::size_t i = 0; i < starts.size(); ++i) {
        const double endS = i + 1 < starts.size() ? starts[i + 1] : mixed.spec.durationS;
        ranges.push_back({static_cast<Eigen::Index>(std::lround((starts[i] + kSettleS) * fsHz)),
                          static_cast<Eigen::Index>(std::lround(endS * fsHz))});
    }
    return ranges;
}

// 1-sigma (standard deviation, mean removed) of the error over the given ranges together.
double errorSigma(const Eigen::VectorXd& estimateDps, const Eigen::VectorXd& referenceDps,
                  const std::vector<SampleRange>& ranges) {
    double sum = 0.0;
    double count = 0.0;
    for (const SampleRange& r : ranges) {
        sum += (estimateDps - referenceDps).segment(r.first, r.end - r.first).sum();
        count += static_cast<double>(r.end - r.first);
    }
    const double mean = sum / count;
    double squares = 0.0;
    for (const SampleRange& r : ranges) {
        squares += ((estimateDps - referenceDps).segment(r.first, r.end - r.first).array() - mean)
                       .square()
                       .sum();
    }
    return std::sqrt(squares / count);
}

// Per segment, then over the whole record (the last entry).
std::vector<double> segmentSigmas(const Eigen::VectorXd& estimateDps,
                                  const Eigen::VectorXd& referenceDps,
                                  const std::vector<SampleRange>& ranges) {
    std::vector<double> sigmas;
    for (const SampleRange& r : ranges) {
        sigmas.push_back(errorSigma(estimateDps, referenceDps, {r}));
    }
    sigmas.push_back(errorSigma(estimateDps, referenceDps, ranges));
    return sigmas;
}

template <class Filter> Eigen::VectorXd run(Filter& filter, const Recording& recording) {
    Eigen::VectorXd out(recording.sampleCount());
    filter.process(recording.ratesDps, out);
    return out;
}

// The fixed models' 1-sigma errors on one mixed record, per segment and overall. The best fixed
// q_omega is searched on a grid of 8 values per decade from 1 to 1e8 deg/h, separately for each
// segment (bestPerSegment) and for the record as a whole (bestSingle).
struct MixedRecord {
    explicit MixedRecord(std::uint64_t seed)
        : preset(scenario("mixed", seed))
        , recording(simulateArray(preset.spec))
        , ranges(settledSegments(preset)) {}

    std::vector<double> sigmas(const Eigen::VectorXd& estimateDps) const {
        return segmentSigmas(estimateDps, *recording.referenceDps, ranges);
    }

    Scenario preset;
    Recording recording;
    std::vector<SampleRange> ranges;
};

struct FixedModelFigures {
    std::vector<double> differencing;
    std::vector<double> bestPerSegment;
    std::vector<double> bestPerSegmentQOmega;
    std::vector<double> bestSingle;
    double bestSingleQOmega = 0.0;
};

FixedModelFigures fixedModelFigures(const MixedRecord& mixed) {
    const GyroArrayModel& array = mixed.preset.spec.array;
    FixedModelFigures f;
    DifferencingFilter differencing(array);
    f.differencing = mixed.sigmas(run(differencing, mixed.recording));
    const std::size_t entries = mixed.ranges.size() + 1;
    f.bestPerSegment.assign(entries, std::numeric_limits<double>::infinity());
    f.bestPerSegmentQOmega.assign(entries, 0.0);
    for (int step = 0; step <= 64; ++step) {
        const double qOmega = std::pow(10.0, step / 8.0);
        DirectFilter direct(array, qOmega);
        const std::vector<double> sigmas = mixed.sigmas(run(direct, mixed.recording));
        for (std::size_t i = 0; i < entries; ++i) {
            if (sigmas[i] < f.bestPerSegment[i]) {
                f.bestPerSegment[i] = sigmas[i];
                f.bestPerSegmentQOmega[i] = qOmega;
            }
        }
    }
    f.bestSingleQOmega = f.bestPerSegmentQOmega.back();
    DirectFilter bestSingle(array, f.bestSingleQOmega);
    f.bestSingle = mixed.sigmas(run(bestSingle, mixed.recording));
    return f;
}

std::vector<double> adaptiveFigures(const MixedRecord& mixed, const AdaptiveOptions& options) {
    AdaptiveDirectFilter adaptive(mixed.preset.spec.array, options);
    return mixed.sigmas(run(adaptive, mixed.recording));
}

void printRow(const char* name, const std::vector<double>& sigmas) {
    std::printf("| %-34s |", name);
    for (const double s : sigmas) {
        std::printf(" %.4f |", s);
    }
    std::printf("\n");
}

constexpr std::size_t kStill1 = 0;
constexpr std::size_t kSwing = 1;
constexpr std::size_t kStill2 = 2;
constexpr std::size_t kHeld = 3;
constexpr std::size_t kWhole = 4;

// The targets on one record: still and held segments <= 1/4 of the differencing model,
// the swing <= 1.25 x its best fixed q_omega, the whole record <= 0.8 x the best single one.
void expectTargets(const std::vector<double>& adaptive, const FixedModelFigures& fixed) {
    for (const std::size_t still : {kStill1, kStill2, kHeld}) {
        EXPECT_LE(adaptive[still], 0.25 * fixed.differencing[still]) << "segment " << still;
    }
    EXPECT_LE(adaptive[kSwing], 1.25 * fixed.bestPerSegment[kSwing]);
    EXPECT_LE(adaptive[kWhole], 0.8 * fixed.bestSingle[kWhole]);
}

void addMean(std::vector<double>& sums, const std::vector<double>& values, std::size_t count) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        sums[i] += values[i] / static_cast<double>(count);
    }
}

// On every seed. The table printed is the mean over the seeds (the one in docs/adaptive-model.md).
TEST(AdaptiveDirectFilter, MeetsTheSegmentTargetsOnTheMixedPreset) {
    const std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};
    std::vector<std::vector<double>> means(5, std::vector<double>(kWhole + 1, 0.0));
    double worstStill = 0.0; // adaptive / differencing, still and held segments
    double worstSwing = 0.0; // adaptive / best fixed q_omega for the swing
    double worstWhole = 0.0; // adaptive / best single fixed q_omega, whole record
    for (const std::uint64_t seed : seeds) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const MixedRecord mixed(seed);
        const FixedModelFigures fixed = fixedModelFigures(mixed);
        const std::vector<double> adaptive = adaptiveFigures(mixed, {});
        expectTargets(adaptive, fixed);
        for (const std::size_t still : {kStill1, kStill2, kHeld}) {
            worstStill = std::max(worstStill, adaptive[still] / fixed.differencing[still]);
        }
        worstSwing = std::max(worstSwing, adaptive[kSwing] / fixed.bestPerSegment[kSwing]);
        worstWhole = std::max(worstWhole, adaptive[kWhole] / fixed.bestSingle[kWhole]);
        addMean(means[0], fixed.differencing, seeds.size());
        addMean(means[1], fixed.bestPerSegment, seeds.size());
        addMean(means[2], fixed.bestPerSegmentQOmega, seeds.size());
        addMean(means[3], fixed.bestSingle, seeds.size());
        addMean(means[4], adaptive, seeds.size());
        std::printf("seed %llu: best single fixed q_omega %.4g deg/h\n",
                    static_cast<unsigned long long>(seed), fixed.bestSingleQOmega);
    }
    std::printf("| 1-sigma error [deg/s], mean of 5 seeds | still 1-30 s | swing 31-60 s | still "
                "61-90 s | held 91-120 s | whole |\n");
    printRow("differencing", means[0]);
    printRow("best fixed q_omega per segment", means[1]);
    printRow("  (its q_omega [deg/h], mean)", means[2]);
    printRow("best single fixed q_omega", means[3]);
    printRow("adaptive (defaults)", means[4]);
    std::printf("worst seed: still/held %.3f x differencing (target 0.25), swing %.3f x best fixed "
                "(1.25), whole %.3f x best single fixed (0.8)\n",
                worstStill, worstSwing, worstWhole);
}

// The defaults are not a knife edge: the targets hold over a decade or more of each parameter.
TEST(AdaptiveDirectFilter, TargetsHoldAcrossItsParameterRange) {
    struct Variant {
        const char* name;
        AdaptiveOptions options;
    };
    const auto with = [](double minQ, double maxQ, int perDecade, double switchRate) {
        return AdaptiveOptions{minQ, maxQ, perDecade, switchRate};
    };
    const std::vector<Variant> variants = {
        {"bank 1 .. 1e6", with(1.0, 1e6, 2, 0.1)},
        {"bank 100 .. 1e6", with(100.0, 1e6, 2, 0.1)},
        {"bank 10 .. 1e7", with(10.0, 1e7, 2, 0.1)},
        {"1 model per decade", with(10.0, 1e6, 1, 0.1)},
        {"4 models per decade", with(10.0, 1e6, 4, 0.1)},
        {"switch rate 0.01 /s", with(10.0, 1e6, 2, 0.01)},
        {"switch rate 0.03 /s", with(10.0, 1e6, 2, 0.03)},
        {"switch rate 0.3 /s", with(10.0, 1e6, 2, 0.3)},
        {"switch rate 1 /s", with(10.0, 1e6, 2, 1.0)},
    };
    const std::vector<std::uint64_t> seeds = {1, 2, 3};
    std::vector<std::vector<double>> means(variants.size(), std::vector<double>(kWhole + 1, 0.0));
    for (const std::uint64_t seed : seeds) {
        const MixedRecord mixed(seed);
        const FixedModelFigures fixed = fixedModelFigures(mixed);
        for (std::size_t v = 0; v < variants.size(); ++v) {
            SCOPED_TRACE(std::string(variants[v].name) + ", seed " + std::to_string(seed));
            const std::vector<double> adaptive = adaptiveFigures(mixed, variants[v].options);
            expectTargets(adaptive, fixed);
            addMean(means[v], adaptive, seeds.size());
        }
    }
    std::printf("| adaptive, 1-sigma [deg/s], mean of 3 seeds | still 1 | swing | still 2 | held | "
                "whole |\n");
    for (std::size_t v = 0; v < variants.size(); ++v) {
        printRow(variants[v].name, means[v]);
    }
}

// ---------------------------------------------------------------- theory limit

GyroArrayModel sixAdxrsLike() {
    return GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
}

// A spread of ARW: the bank runs the relative-bias filter (c != g).
GyroArrayModel unequalSix() {
    std::vector<GyroNoise> noise;
    for (const double scale : {1.0, 1.5, 0.8, 1.2, 1.0, 2.0}) {
        noise.push_back({scale * 6.2 / 60.0, 100.0 / 216000.0});
    }
    return GyroArrayModel(noise, 200.0);
}

Recording mixedRecording(std::uint64_t seed) {
    return simulateArray(scenario("mixed", seed).spec);
}

AdaptiveOptions singleModel(double qOmega) {
    AdaptiveOptions options;
    options.minQOmegaDegH = qOmega;
    options.maxQOmegaDegH = qOmega;
    return options;
}

// With one model there is nothing to mix or weigh: the IMM is the Kalman filter of the direct
// model at that q_omega, for identical gyros exactly (the differences decouple).
TEST(AdaptiveDirectFilter, OneModelBankIsTheDirectModel) {
    const GyroArrayModel array = sixAdxrsLike();
    ASSERT_TRUE(adaptiveBankIsExact(array));
    const Recording recording = mixedRecording(7);
    for (const InitialStateMode start : {InitialStateMode::FirstSample, InitialStateMode::Zero}) {
        for (const double qOmega : {10.0, 1e3, 1e5, 1e7}) {
            SCOPED_TRACE(qOmega);
            FilterOptions options;
            options.initialState = start;
            options.steadyStateFastPath = false; // the reference: the time-varying filter
            DirectFilter direct(array, qOmega, options);
            AdaptiveDirectFilter adaptive(array, singleModel(qOmega), options);
            ASSERT_EQ(adaptive.bankQOmegaDegH().size(), 1);
            Eigen::VectorXf qOmegaDegH(recording.sampleCount());
            Eigen::VectorXd out(recording.sampleCount());
            adaptive.process(recording.ratesDps, out, qOmegaDegH);
            const Eigen::VectorXd expected = run(direct, recording);
            EXPECT_LE((out - expected).cwiseAbs().maxCoeff(), 1e-12);
            EXPECT_NEAR(qOmegaDegH.minCoeff(), qOmega, 1e-12 * qOmega);
            EXPECT_NEAR(qOmegaDegH.maxCoeff(), qOmega, 1e-12 * qOmega);
        }
    }
}

// Where the bank only approximates the direct models (c != g), the approximation must cost
// less than 1 % of the fused error: a realistic spread of ARW, and one gyro drifting 50 times
// faster than the others.
TEST(AdaptiveDirectFilter, OneModelBankIsCloseToTheDirectModelForUnequalGyros) {
    const auto gyros = [](const std::vector<double>& arw, const std::vector<double>& rrw) {
        std::vector<GyroNoise> noise;
        for (std::size_t i = 0; i < arw.size(); ++i) {
            noise.push_back({arw[i] / 60.0, rrw[i] / 216000.0});
        }
        return GyroArrayModel(noise, 200.0);
    };
    const std::vector<GyroArrayModel> arrays = {
        unequalSix(),
        gyros(std::vector<double>(6, 6.2), {100.0, 100.0, 100.0, 100.0, 100.0, 5000.0}),
    };
    for (std::size_t a = 0; a < arrays.size(); ++a) {
        ASSERT_FALSE(adaptiveBankIsExact(arrays[a]));
        const Recording recording =
            simulateArray({arrays[a], scenario("mixed", 1).spec.input, 120.0, 1, {}});
        const Eigen::VectorXd& truth = *recording.referenceDps;
        const auto rms = [&](const Eigen::VectorXd& estimate) {
            return std::sqrt((estimate - truth).array().square().mean());
        };
        for (const double qOmega : {10.0, 1e3, 1e5}) {
            SCOPED_TRACE("array " + std::to_string(a) + ", q_omega " + std::to_string(qOmega));
            DirectFilter direct(arrays[a], qOmega);
            AdaptiveDirectFilter adaptive(arrays[a], singleModel(qOmega));
            EXPECT_LE(rms(run(adaptive, recording)), 1.01 * rms(run(direct, recording)));
        }
    }
}

TEST(AdaptiveDirectFilter, ExactBankOnlyWhenTheWeightsAgree) {
    EXPECT_TRUE(adaptiveBankIsExact(sixAdxrsLike()));
    // Unequal ARW: the BLUE weights c are not parallel to 1, so W Q_b c != 0.
    const GyroArrayModel unequal({{0.1, 1e-4}, {0.2, 1e-4}, {0.1, 1e-4}}, 100.0);
    EXPECT_FALSE(adaptiveBankIsExact(unequal));
    // The noise weights c (1 / ARW^2) and the mean-bias weights g (1 / RRW^2) agree when the RRW
    // scale with the ARW.
    const GyroArrayModel proportional({{0.1, 1e-4}, {0.2, 2e-4}, {0.1, 1e-4}}, 100.0);
    EXPECT_TRUE(adaptiveBankIsExact(proportional));
    // Drift-free gyros pin the mean bias on themselves.
    const GyroArrayModel oneDriftFree({{0.1, 0.0}, {0.1, 1e-4}, {0.1, 1e-4}}, 100.0);
    EXPECT_FALSE(adaptiveBankIsExact(oneDriftFree));
}

// The step to the held rate (90 s): the likelihood of the low-q_omega models collapses on the
// first sample after it, so the bank jumps to the top at once and settles back within the 1 s the
// statistics skip; a fixed q_omega good for the held segment (1e3) is still far off by then.
TEST(AdaptiveDirectFilter, NoticesAStepAtOnce) {
    const MixedRecord mixed(1);
    const Eigen::VectorXd& truth = *mixed.recording.referenceDps;
    const Eigen::Index step = mixed.ranges[kHeld].first - 200; // 90 s
    ASSERT_EQ(truth(step - 1), 0.0);
    ASSERT_EQ(truth(step), 40.0);
    AdaptiveDirectFilter adaptive(mixed.preset.spec.array);
    Eigen::VectorXd out(mixed.recording.sampleCount());
    Eigen::VectorXf qOmegaDegH(mixed.recording.sampleCount());
    adaptive.process(mixed.recording.ratesDps, out, qOmegaDegH);
    DirectFilter fixed(mixed.preset.spec.array, 1e3);
    const Eigen::VectorXd fixedOut = run(fixed, mixed.recording);
    const auto worst = [&](const Eigen::VectorXd& e, Eigen::Index from, Eigen::Index to) {
        return (e - truth).segment(from, to - from).cwiseAbs().maxCoeff();
    };
    EXPECT_LE(qOmegaDegH(step - 1), 1e3);
    EXPECT_GE(qOmegaDegH(step), 1e5);
    EXPECT_LE(qOmegaDegH(step + 199), 1e3);
    // 0.1 s .. 1 s after the step: within 0.5 deg/s, less than the plain mean's 1-sigma (0.6).
    EXPECT_LE(worst(out, step + 20, step + 200), 0.5);
    EXPECT_GT(worst(fixedOut, step + 20, step + 200), 10.0);
    std::printf("step at 90 s: q_omega %.3g -> %.3g -> %.3g deg/h (samples -1, 0, +199); worst "
                "error 0.1-1 s after: adaptive %.3f, direct q_omega 1e3 %.3f deg/s\n",
                static_cast<double>(qOmegaDegH(step - 1)), static_cast<double>(qOmegaDegH(step)),
                static_cast<double>(qOmegaDegH(step + 199)), worst(out, step + 20, step + 200),
                worst(fixedOut, step + 20, step + 200));
}

// ---------------------------------------------------------------- limits

// The limits docs/adaptive-model.md states. A wrong noise model misleads the bank: with the ARW
// set to half the true one every innovation looks twice too large (four times the variance), so
// the bank stays high in the still segments and loses its advantage there; with it set to twice
// the true one the bank stays low, lags in the swing, and is still better than any fixed q_omega.
TEST(AdaptiveDirectFilter, AWrongArwMisleadsTheBank) {
    const MixedRecord mixed(1);
    const FixedModelFigures fixed = fixedModelFigures(mixed);
    const auto adaptiveWithArw = [&](double arwDegPerSqrtHour, Eigen::VectorXf& qOmegaDegH) {
        AdaptiveDirectFilter adaptive(
            GyroArrayModel::identical(6, 200.0, arwDegPerSqrtHour, 100.0));
        Eigen::VectorXd out(mixed.recording.sampleCount());
        qOmegaDegH.resize(mixed.recording.sampleCount());
        adaptive.process(mixed.recording.ratesDps, out, qOmegaDegH);
        return mixed.sigmas(out);
    };
    Eigen::VectorXf qOmegaDegH;
    const std::vector<double> understated = adaptiveWithArw(3.1, qOmegaDegH);
    const SampleRange still = mixed.ranges[kStill2];
    std::vector<double> stillQ(qOmegaDegH.data() + still.first, qOmegaDegH.data() + still.end);
    std::nth_element(stillQ.begin(),
                     stillQ.begin() + static_cast<std::ptrdiff_t>(stillQ.size() / 2), stillQ.end());
    const double medianStillQ = stillQ[stillQ.size() / 2];
    EXPECT_GE(medianStillQ, 1e4);
    for (const std::size_t s : {kStill1, kStill2, kHeld}) {
        EXPECT_GT(understated[s], 0.5 * fixed.differencing[s]) << "segment " << s;
    }
    EXPECT_GT(understated[kWhole], fixed.bestSingle[kWhole]);

    const std::vector<double> overstated = adaptiveWithArw(12.4, qOmegaDegH);
    const std::vector<double> right = adaptiveWithArw(6.2, qOmegaDegH);
    EXPECT_GT(overstated[kSwing], 1.25 * right[kSwing]);
    EXPECT_LT(overstated[kWhole], fixed.bestSingle[kWhole]);
    std::printf("ARW x 0.5: still %.4f / %.4f / held %.4f, whole %.4f, median q in still 2 %.4g "
                "deg/h; ARW x 2: swing %.4f, whole %.4f\n",
                understated[kStill1], understated[kStill2], understated[kHeld], understated[kWhole],
                medianStillQ, overstated[kSwing], overstated[kWhole]);
}

// The 1-sigma removes the mean error, so it forgives a fixed filter its constant lag on a ramp
// and not the bank its varying one; the RMS, which counts the lag, puts them level.
TEST(AdaptiveDirectFilter, OnARampTheSigmaFavoursALaggingFixedModel) {
    const GyroArrayModel array = sixAdxrsLike();
    const Recording recording =
        simulateArray({array, RateProfile::ramp(0.0, 0.2, 0.0), 120.0, 1, {}});
    const Eigen::VectorXd& truth = *recording.referenceDps;
    const std::vector<SampleRange> all = {{200, recording.sampleCount()}};
    const auto rms = [&](const Eigen::VectorXd& e) {
        return std::sqrt((e - truth).tail(recording.sampleCount() - 200).array().square().mean());
    };
    double bestSigma = HUGE_VAL;
    double bestRms = HUGE_VAL;
    for (int step = 0; step <= 64; ++step) {
        DirectFilter direct(array, std::pow(10.0, step / 8.0));
        const Eigen::VectorXd e = run(direct, recording);
        bestSigma = std::min(bestSigma, errorSigma(e, truth, all));
        bestRms = std::min(bestRms, rms(e));
    }
    AdaptiveDirectFilter adaptive(array);
    const Eigen::VectorXd e = run(adaptive, recording);
    const double adaptiveSigma = errorSigma(e, truth, all);
    EXPECT_GT(adaptiveSigma, 2.0 * bestSigma);
    EXPECT_LE(rms(e), 1.25 * bestRms);
    std::printf(
        "ramp 0.2 deg/s^2: adaptive 1-sigma %.4f RMS %.4f; best fixed 1-sigma %.4f RMS %.4f\n",
        adaptiveSigma, rms(e), bestSigma, bestRms);
}

// ---------------------------------------------------------------- bank and options

TEST(AdaptiveDirectFilter, BankIsLogSpacedWithItsEnds) {
    const Eigen::VectorXd bank = qOmegaBankDegH({});
    ASSERT_EQ(bank.size(), 11); // 1e1 .. 1e6, 2 per decade
    for (Eigen::Index j = 0; j < bank.size(); ++j) {
        const double expected = std::pow(10.0, 1.0 + 0.5 * static_cast<double>(j));
        EXPECT_NEAR(bank(j), expected, 1e-12 * expected);
    }
    AdaptiveOptions odd;
    odd.minQOmegaDegH = 3.0;
    odd.maxQOmegaDegH = 7000.0;
    odd.modelsPerDecade = 3;
    const Eigen::VectorXd oddBank = qOmegaBankDegH(odd);
    EXPECT_EQ(oddBank(0), 3.0);
    EXPECT_EQ(oddBank(oddBank.size() - 1), 7000.0);
    EXPECT_EQ(oddBank.size(), 11); // log10(7000/3) = 3.37 decades -> 10 steps
}

TEST(AdaptiveDirectFilter, InvalidOptionsAndBlocksThrow) {
    const GyroArrayModel array = sixAdxrsLike();
    const auto rejects = [&](AdaptiveOptions o) {
        EXPECT_THROW(AdaptiveDirectFilter(array, o), std::invalid_argument);
    };
    AdaptiveOptions o;
    o.minQOmegaDegH = 0.0;
    rejects(o);
    o = {};
    o.maxQOmegaDegH = 1.0; // below min
    rejects(o);
    o = {};
    o.maxQOmegaDegH = HUGE_VAL;
    rejects(o);
    o = {};
    o.modelsPerDecade = 0;
    rejects(o);
    o = {};
    o.switchRatePerS = 0.0;
    rejects(o);
    o = {};
    o.switchRatePerS = std::nan("");
    rejects(o);

    AdaptiveDirectFilter filter(array);
    Eigen::VectorXd out(10);
    EXPECT_THROW(filter.process(Eigen::MatrixXd::Zero(5, 10), out), std::invalid_argument);
    EXPECT_THROW(filter.process(Eigen::MatrixXd::Zero(6, 9), out), std::invalid_argument);
    Eigen::VectorXf shortQ(3);
    try {
        filter.process(Eigen::MatrixXd::Zero(6, 10), out, shortQ);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("adaptive q_omega"), std::string::npos) << e.what();
    }
    EXPECT_EQ(filter.sampleCount(), 0);
}

// ---------------------------------------------------------------- streaming properties

struct Output {
    Eigen::VectorXd estimateDps;
    Eigen::VectorXf qOmegaDegH;
};

Output runInBlocks(AdaptiveDirectFilter& filter, const Eigen::MatrixXd& ratesDps,
                   const std::vector<Eigen::Index>& blockSizes) {
    Output out{Eigen::VectorXd(ratesDps.cols()), Eigen::VectorXf(ratesDps.cols())};
    Eigen::Index start = 0;
    std::size_t next = 0;
    while (start < ratesDps.cols()) {
        const Eigen::Index size =
            std::min(next < blockSizes.size() ? blockSizes[next++] : ratesDps.cols(),
                     ratesDps.cols() - start);
        filter.process(ratesDps.middleCols(start, size), out.estimateDps.segment(start, size),
                       out.qOmegaDegH.segment(start, size));
        start += size;
    }
    return out;
}

// Both paths: the plain common mode (identical gyros) and the relative-bias filter (unequal).
const std::vector<GyroArrayModel>& bothPaths() {
    static const std::vector<GyroArrayModel> arrays = {sixAdxrsLike(), unequalSix()};
    return arrays;
}

TEST(AdaptiveDirectFilter, SameBitsWhateverTheBlockSizes) {
    const Recording recording = mixedRecording(3);
    for (const GyroArrayModel& array : bothPaths()) {
        SCOPED_TRACE(adaptiveBankIsExact(array) ? "exact" : "relative-bias filter");
        AdaptiveDirectFilter whole(array);
        const Output reference = runInBlocks(whole, recording.ratesDps, {});
        AdaptiveDirectFilter pieces(array);
        const Output split = runInBlocks(pieces, recording.ratesDps, {1, 7, 0, 1000, 1, 4096, 333});
        EXPECT_EQ(split.estimateDps, reference.estimateDps);
        EXPECT_EQ(split.qOmegaDegH, reference.qOmegaDegH);
        EXPECT_EQ(pieces.sampleCount(), recording.sampleCount());
        // The estimate-only overload runs the same step.
        AdaptiveDirectFilter estimateOnly(array);
        EXPECT_EQ(run(estimateOnly, recording), reference.estimateDps);
    }
}

TEST(AdaptiveDirectFilter, DeterministicAndResetStartsAfresh) {
    const Recording recording = mixedRecording(4);
    for (const GyroArrayModel& array : bothPaths()) {
        SCOPED_TRACE(adaptiveBankIsExact(array) ? "exact" : "relative-bias filter");
        AdaptiveDirectFilter first(array);
        AdaptiveDirectFilter second(array);
        const Output a = runInBlocks(first, recording.ratesDps, {});
        const Output b = runInBlocks(second, recording.ratesDps, {});
        EXPECT_EQ(a.estimateDps, b.estimateDps);
        EXPECT_EQ(a.qOmegaDegH, b.qOmegaDegH);

        const double priorQOmega = second.bankQOmegaDegH().array().log().mean();
        second.reset();
        EXPECT_EQ(second.sampleCount(), 0);
        EXPECT_NEAR(std::log(second.qOmegaDegH()), priorQOmega, 1e-12); // uniform prior again
        const Output again = runInBlocks(second, recording.ratesDps, {});
        EXPECT_EQ(again.estimateDps, a.estimateDps);
        EXPECT_EQ(again.qOmegaDegH, a.qOmegaDegH);
    }
}

TEST(AdaptiveDirectFilter, EstimateAtSampleKIgnoresLaterSamples) {
    const Recording recording = mixedRecording(5);
    const Eigen::Index changeAt = 7000;
    Eigen::MatrixXd altered = recording.ratesDps;
    altered.rightCols(altered.cols() - changeAt).array() += 25.0;
    AdaptiveDirectFilter original(unequalSix()); // the relative-bias filter must be causal too
    AdaptiveDirectFilter changed(unequalSix());
    const Output a = runInBlocks(original, recording.ratesDps, {});
    const Output b = runInBlocks(changed, altered, {});
    EXPECT_EQ(a.estimateDps.head(changeAt), b.estimateDps.head(changeAt));
    EXPECT_EQ(a.qOmegaDegH.head(changeAt), b.qOmegaDegH.head(changeAt));
    EXPECT_NE(a.estimateDps(changeAt), b.estimateDps(changeAt)); // and the change is seen at once
}

TEST(AdaptiveDirectFilter, ProbabilitiesStayADistribution) {
    const Recording recording = mixedRecording(6);
    AdaptiveDirectFilter filter(sixAdxrsLike());
    Eigen::VectorXd out(1);
    for (Eigen::Index k = 0; k < recording.sampleCount(); k += 97) {
        filter.process(recording.ratesDps.col(k), out);
        const Eigen::VectorXd& mu = filter.modelProbabilities();
        ASSERT_NEAR(mu.sum(), 1.0, 1e-12);
        ASSERT_GE(mu.minCoeff(), 0.0);
        ASSERT_GE(filter.qOmegaDegH(), filter.bankQOmegaDegH()(0) * (1.0 - 1e-12));
        ASSERT_LE(filter.qOmegaDegH(),
                  filter.bankQOmegaDegH()(filter.bankQOmegaDegH().size() - 1) * (1.0 + 1e-12));
    }
}

} // namespace
} // namespace vgyro
