// q_omega tuning: the golden-section search on a function with a known minimum, the tuned
// optimum against a fine grid evaluated here, the figures against an independent error
// computation, determinism across thread counts, cancellation, and maximum likelihood on
// simulated random-walk rates (whose true q_omega is known).

#include "core/analysis/q_omega_tuning.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "core/sim/scenarios.hpp"
#include "tests/core/array_spec.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

namespace vgyro {
namespace {

// The error's population standard deviation, written out here.
double errorStd(const Eigen::VectorXd& estimate, const Eigen::VectorXd& reference) {
    const Eigen::ArrayXd e = (estimate - reference).array();
    return std::sqrt((e - e.mean()).square().mean());
}

double directErrorStd(const Recording& rec, const QOmegaTuningSpec& spec, double qOmega) {
    DirectFilter filter(spec.array, qOmega, spec.options);
    Eigen::VectorXd estimate(rec.sampleCount());
    filter.process(rec.ratesDps, estimate);
    return errorStd(estimate, *rec.referenceDps);
}

// A minute of the paper's turntable swing (Table 5): the error has a clear minimum in q.
Recording swingRecording() {
    Scenario sc = scenario("table5-turntable-swing", 3);
    sc.spec.durationS = 30.0;
    return simulateArray(sc.spec);
}

QOmegaTuningSpec swingSpec() {
    return QOmegaTuningSpec(scenario("table5-turntable-swing", 3).spec.array);
}

TEST(GoldenSection, FindsTheMinimumOfAParabola) {
    const auto f = [](double x) { return (x - 0.3) * (x - 0.3) + 1.0; };
    std::vector<std::pair<double, double>> visited;
    const GoldenSectionResult result = goldenSectionMinimum(
        f,
        [&](double a, double b) {
            return std::pair{f(a), f(b)};
        },
        0.0, 1.0, 1e-6, visited);
    EXPECT_NEAR(result.x, 0.3, 1e-6);
    EXPECT_NEAR(result.value, 1.0, 1e-12);
    EXPECT_EQ(static_cast<int>(visited.size()), goldenSectionEvaluations(1.0, 1e-6));
    // The bracket shrinks by 0.618 per evaluation: 1e-6 needs 2 + 28 evaluations.
    EXPECT_EQ(goldenSectionEvaluations(1.0, 1e-6), 2 + 28);
}

TEST(QOmegaTuning, GridValuesAreTheDirectModelsErrorAndTheDifferencingIsFlat) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.gridPoints = 11;
    const QOmegaTuning tuning = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    ASSERT_EQ(tuning.grid.size(), 11U);
    for (std::size_t i = 0; i < tuning.grid.size(); ++i) {
        const double q = std::pow(10.0, static_cast<double>(i)); // 1 .. 1e10, one per decade
        EXPECT_NEAR(tuning.grid[i].qOmegaDegH, q, 1e-12 * q);
        const double expected = directErrorStd(rec, spec, tuning.grid[i].qOmegaDegH);
        EXPECT_NEAR(tuning.grid[i].value, expected, 1e-12 * expected) << q;
    }
    DifferencingFilter differencing(spec.array, spec.options);
    Eigen::VectorXd estimate(rec.sampleCount());
    differencing.process(rec.ratesDps, estimate);
    ASSERT_TRUE(tuning.differencingValue.has_value());
    EXPECT_NEAR(*tuning.differencingValue, errorStd(estimate, *rec.referenceDps), 1e-12);
}

TEST(QOmegaTuning, GoldenSectionOptimumIsTheFineGridsMinimum) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.log10Tolerance = 1e-3;
    const QOmegaTuning tuning = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    const double bestLog = std::log10(tuning.best.qOmegaDegH);
    // A fine grid (0.002 decades) over the coarse grid's bracket (+-0.25 decades).
    const double step = 0.002;
    double fineBestLog = 0.0;
    double fineMin = std::numeric_limits<double>::infinity();
    for (double x = bestLog - 0.25; x <= bestLog + 0.25; x += step) {
        const double value = directErrorStd(rec, spec, std::pow(10.0, x));
        if (value < fineMin) {
            fineMin = value;
            fineBestLog = x;
        }
    }
    EXPECT_NEAR(bestLog, fineBestLog, spec.log10Tolerance + step);
    EXPECT_LE(tuning.best.value, fineMin * (1.0 + 1e-6));
    // And better than every coarse grid point.
    for (const TuningPoint& p : tuning.grid) {
        EXPECT_LE(tuning.best.value, p.value);
    }
    EXPECT_FALSE(tuning.bestAtRangeEnd);
    // Cut the range below the optimum: the best is then its upper end, and says so.
    spec.maxQOmegaDegH = tuning.best.qOmegaDegH / 10.0;
    const QOmegaTuning cut = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    EXPECT_TRUE(cut.bestAtRangeEnd);
    EXPECT_NEAR(std::log10(cut.best.qOmegaDegH), std::log10(spec.maxQOmegaDegH),
                spec.log10Tolerance);
}

TEST(QOmegaTuning, TheResultDoesNotDependOnTheThreadCount) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.gridPoints = 9;
    spec.criterion = TuningCriterion::ErrorRms;
    spec.threads = 1;
    const QOmegaTuning one = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    spec.threads = 3;
    const QOmegaTuning three = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    ASSERT_EQ(one.grid.size(), three.grid.size());
    ASSERT_EQ(one.refinement.size(), three.refinement.size());
    for (std::size_t i = 0; i < one.grid.size(); ++i) {
        EXPECT_EQ(one.grid[i].value, three.grid[i].value);
    }
    for (std::size_t i = 0; i < one.refinement.size(); ++i) {
        EXPECT_EQ(one.refinement[i].qOmegaDegH, three.refinement[i].qOmegaDegH);
        EXPECT_EQ(one.refinement[i].value, three.refinement[i].value);
    }
    EXPECT_EQ(one.best.qOmegaDegH, three.best.qOmegaDegH);
}

TEST(QOmegaTuning, ReportsProgressAndStopsWhenCancelled) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.gridPoints = 6;
    spec.threads = 2;
    std::vector<std::pair<int, int>> progress;
    TuningControl control;
    control.progress = [&](int done, int total) { progress.emplace_back(done, total); };
    const QOmegaTuning tuning = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec, control);
    ASSERT_FALSE(progress.empty());
    // 6 grid points + the differencing model, then the golden section.
    const int runs = static_cast<int>(tuning.grid.size() + tuning.refinement.size()) + 1;
    EXPECT_EQ(progress.back().first, runs);
    EXPECT_EQ(progress.back().second, runs);
    for (std::size_t i = 1; i < progress.size(); ++i) {
        EXPECT_GT(progress[i].first, progress[i - 1].first);
    }

    std::atomic<int> asked = 0;
    control.cancelled = [&] { return ++asked > 2; };
    EXPECT_THROW(tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec, control),
                 TuningCancelled);
    EXPECT_EQ(asked.load(), 3);
}

TEST(QOmegaTuning, ACancelStopsARunningFilterWithinOneBlock) {
    // One thread, blocks of 1000 samples: a cancel seen at the second question stops the
    // first filter run after its first block, before any run has finished.
    const Recording rec = swingRecording();
    ASSERT_GT(rec.sampleCount(), 3000);
    QOmegaTuningSpec spec = swingSpec();
    spec.gridPoints = 2;
    spec.threads = 1;
    int asked = 0;
    int runsDone = 0;
    TuningControl control;
    control.samplesPerCheck = 1000;
    control.cancelled = [&] { return ++asked > 2; };
    control.progress = [&](int done, int) { runsDone = done; };
    EXPECT_THROW(tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec, control),
                 TuningCancelled);
    // Asked before the batch, before block 1 (no), before block 2 (yes).
    EXPECT_EQ(asked, 3);
    EXPECT_EQ(runsDone, 0);
}

TEST(QOmegaTuning, BlockwiseFilteringGivesTheWholeRunsFigures) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.gridPoints = 5;
    const QOmegaTuning whole = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec);
    TuningControl control;
    control.samplesPerCheck = 777; // not a divisor of the length: a short last block
    const QOmegaTuning blocks = tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec, control);
    ASSERT_EQ(whole.grid.size(), blocks.grid.size());
    for (std::size_t i = 0; i < whole.grid.size(); ++i) {
        EXPECT_DOUBLE_EQ(whole.grid[i].value, blocks.grid[i].value);
    }
    EXPECT_DOUBLE_EQ(whole.differencingValue.value(), blocks.differencingValue.value());
}

TEST(QOmegaTuning, RefusesAnErrorCriterionWithoutReferenceAndABadRange) {
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    EXPECT_THROW(tuneQOmega(rec, ReferenceSignal::none(), spec), std::invalid_argument);
    spec.minQOmegaDegH = 1e5;
    spec.maxQOmegaDegH = 1e3;
    EXPECT_THROW(tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec), std::invalid_argument);
    spec.minQOmegaDegH = 0.0;
    EXPECT_THROW(tuneQOmega(rec, ReferenceSignal::recordingColumn(), spec), std::invalid_argument);
}

TEST(QOmegaLikelihood, TheSpanIsTheLikelihoodGivenTheSamplesBefore) {
    // Chain rule: ln p(y_a..y_b | y_0..y_a-1) = ln p(y_0..y_b) - ln p(y_0..y_a-1).
    const Recording rec = swingRecording();
    QOmegaTuningSpec spec = swingSpec();
    spec.criterion = TuningCriterion::LogLikelihood;
    spec.span = SampleSpan{1000, 2000};
    spec.gridPoints = 5;
    const QOmegaTuning tuning = tuneQOmega(rec, ReferenceSignal::none(), spec);
    for (const TuningPoint& p : tuning.grid) {
        DirectFilter whole(spec.array, p.qOmegaDegH, spec.options);
        DirectFilter head(spec.array, p.qOmegaDegH, spec.options);
        Eigen::VectorXd out(3000);
        whole.processWithLikelihood(rec.ratesDps.leftCols(3000), out);
        head.processWithLikelihood(rec.ratesDps.leftCols(1000), out.head(1000));
        const double expected = whole.logLikelihood() - head.logLikelihood();
        EXPECT_NEAR(p.value, expected, 1e-9 * std::abs(whole.logLikelihood())) << p.qOmegaDegH;
    }
    EXPECT_FALSE(tuning.differencingValue.has_value());
}

// The ADXRS300-like gyros of the static preset (ARW 6.2 deg/sqrt(h), RRW 100 deg/h/sqrt(h)),
// N = 6 at 200 Hz for 10 minutes, the true rate a random walk of strength Q: the maximum
// likelihood estimate of q_omega must recover Q. Its spread follows from the Fisher
// information of a random walk in white noise, T omega_c / 8 for ln sigma_omega^2 with
// omega_c = sigma_omega / sqrt(sigma_n^2 / N): at Q = 1e2 about 7 % (1-sigma) in q_omega,
// less for larger Q, so 20 % is about 3 sigma at the hardest point.
TEST(QOmegaLikelihood, RecoversTheStrengthOfARandomWalkRate) {
    const GyroArrayModel array = GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
    for (double trueQ : {1e2, 1e4, 1e6}) {
        for (std::uint64_t seed : {1U, 2U, 3U}) {
            SCOPED_TRACE("Q " + std::to_string(trueQ) + " seed " + std::to_string(seed));
            const RateProfile walk = RateProfile::randomWalk(trueQ, 1.0 / 200.0, seed + 100);
            const Recording rec =
                simulateArray(SimulationSpec{array, walk, 600.0, seed, Eigen::VectorXd()});
            QOmegaTuningSpec spec(array);
            spec.criterion = TuningCriterion::LogLikelihood;
            // Three decades either side of Q, one decade apart, refined to 0.01 decade
            // (2.3 %): the search itself is tested above, here the estimate.
            spec.minQOmegaDegH = trueQ / 1e3;
            spec.maxQOmegaDegH = trueQ * 1e3;
            spec.gridPoints = 7;
            spec.log10Tolerance = 0.01;
            const QOmegaTuning tuning = tuneQOmega(rec, ReferenceSignal::none(), spec);
            EXPECT_NEAR(tuning.best.qOmegaDegH / trueQ, 1.0, 0.2);
        }
    }
}

} // namespace
} // namespace vgyro
