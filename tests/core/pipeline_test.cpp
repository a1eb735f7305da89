// The fusion pipeline (core/pipeline) without an event loop, so it also runs under
// ThreadSanitizer: the computation's results against the core's own report, what a q_omega or
// span move re-runs, the plot summaries, bad requests, runs superseded from another thread
// while the differencing model runs on a thread of its own; the live computation against the
// batch filters; the files made from results; the adaptive model in each of them; the cache of
// recent results (hits equal fresh runs, other inputs miss, the bounds evict the least recent).

#include "core/analysis/fused_allan.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/filters/adaptive_direct_filter.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/pipeline/fusion_computation.hpp"
#include "core/pipeline/fusion_result_cache.hpp"
#include "core/pipeline/live_computation.hpp"
#include "core/pipeline/result_files.hpp"
#include "core/pipeline/sweep.hpp"
#include "tests/core/fusion_fixture.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

using namespace vgyro;
using vgyro::test::rowLabelled;
using vgyro::test::Swing;

TEST(FusionComputation, TableMatchesTheCoreReport) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr result = computation.run(swing.request(1e4), 1, {});

    FusionReportSpec spec{*swing.array, {}, ReferenceSignal::recordingColumn(), {1e4}, {}};
    const FusionReport core = fusionReport(*swing.recording, spec);
    EXPECT_EQ(result->report.rows.size(), core.rows.size());
    for (std::size_t i = 0; i < core.rows.size(); ++i) {
        EXPECT_EQ(result->report.rows[i].label, core.rows[i].label);
        EXPECT_EQ(result->report.rows[i].error->errorStdDps, core.rows[i].error->errorStdDps);
        EXPECT_EQ(result->report.rows[i].meanDps, core.rows[i].meanDps);
    }
    EXPECT_EQ(result->bandwidth.hz.value(), core.bandwidthHz.front().value());
    EXPECT_EQ(result->dcGain, directDcGainTheory(*swing.array, 1e4));
    // Errors are estimate - reference, sample by sample.
    const Eigen::Index k = swing.recording->sampleCount() / 2;
    const SeriesView directError = estimateErrorView(result, FusedModel::Direct);
    ASSERT_EQ(directError.count, swing.recording->sampleCount());
    EXPECT_EQ(directError.xAt(k), swing.recording->timeS(k));
    EXPECT_EQ(directError.yAt(k), (*result->directDps)(k) - (*swing.recording->referenceDps)(k));
    const SeriesView gyroError = gyroErrorView(result, 2);
    ASSERT_EQ(gyroError.count, swing.recording->sampleCount());
    EXPECT_EQ(gyroError.xAt(k), swing.recording->timeS(k));
    EXPECT_EQ(gyroError.yAt(k),
              swing.recording->ratesDps(2, k) - (*swing.recording->referenceDps)(k));
}

TEST(FusionComputation, TheModelErrorsAreViewsOfOneSharedReference) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    FusionComputation computation;
    FusionRequest request = swing.request(1e4);
    request.adaptive = AdaptiveOptions{};
    const FusionResultPtr result = computation.run(request, 1, {});
    // The reference is the recording's own column, not a copy of it.
    ASSERT_NE(result->referenceDps, nullptr);
    EXPECT_EQ(result->referenceDps->data(), recording.referenceDps->data());

    // Each model's error, sample by sample, is its estimate minus the reference column.
    DirectFilter direct(*swing.array, 1e4, {});
    DifferencingFilter differencing(*swing.array, {});
    AdaptiveDirectFilter adaptive(*swing.array, AdaptiveOptions{}, {});
    const std::pair<FusedModel, Eigen::VectorXd> expected[] = {
        {FusedModel::Direct, runFilter(direct, recording) - *recording.referenceDps},
        {FusedModel::Differencing, runFilter(differencing, recording) - *recording.referenceDps},
        {FusedModel::Adaptive, runFilter(adaptive, recording) - *recording.referenceDps}};
    for (const auto& [model, errorDps] : expected) {
        const SeriesView view = estimateErrorView(result, model);
        ASSERT_EQ(view.count, recording.sampleCount());
        Eigen::Index differing = 0;
        for (Eigen::Index k = 0; k < view.count; ++k) {
            differing += (view.xAt(k) != recording.timeS(k) || view.yAt(k) != errorDps(k)) ? 1 : 0;
        }
        EXPECT_EQ(differing, 0) << static_cast<int>(model);
    }

    // Without a reference there is no error; without the adaptive model, no adaptive error.
    FusionRequest none = swing.request(1e4);
    none.reference.kind = ReferenceSignal::none();
    FusionComputation other;
    const FusionResultPtr withoutReference = other.run(none, 2, {});
    EXPECT_TRUE(estimateErrorView(withoutReference, FusedModel::Direct).empty());
    EXPECT_TRUE(estimateErrorView(withoutReference, FusedModel::Adaptive).empty());
}

TEST(FusionComputation, AComputedReferenceIsSharedWithTheStatistics) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    FusionRequest request = swing.request(1e4);
    request.reference.kind = ReferenceSignal::sine(30.0, 0.25, 0.5, 1.0);
    FusionComputation computation;
    const FusionResultPtr result = computation.run(request, 1, {});
    ASSERT_NE(result->referenceDps, nullptr);
    const Eigen::VectorXd values =
        *referenceValues(ReferenceSignal::sine(30.0, 0.25, 0.5, 1.0), recording);
    EXPECT_TRUE(*result->referenceDps == values);
    // The rows are those of the statistics evaluating the reference themselves.
    FusionReportBuilder own(recording, ReferenceSignal::sine(30.0, 0.25, 0.5, 1.0), std::nullopt);
    EXPECT_EQ(rowLabelled(result->report, "direct").error->errorStdDps,
              own.describe("direct", 1e4, *result->directDps).error->errorStdDps);
    const FusionReport ownReport = own.finish(*swing.array);
    for (const EstimateRow& row : ownReport.rows) {
        EXPECT_EQ(rowLabelled(result->report, row.label).error->rmsErrorDps, row.error->rmsErrorDps)
            << row.label;
    }
    // A reference of another length is refused.
    EXPECT_THROW(FusionReportBuilder(recording, ReferenceSignal::sine(30.0, 0.25, 0.5, 1.0),
                                     std::nullopt,
                                     std::make_shared<const Eigen::VectorXd>(values.head(10))),
                 std::invalid_argument);
}

TEST(FusionComputation, TheAllanCurvesOfTheResultsEstimatesAreThoseOfTheFiltersRunAgain) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    FusionComputation computation;
    const FusionResultPtr result = computation.run(swing.request(1e4), 1, {});
    std::vector<ChannelAllanCurve> fromResult;
    appendFusedAllanCurves(fromResult, *result->directDps, *result->differencingDps,
                           recording.fsHz);
    std::vector<ChannelAllanCurve> fromFilters;
    appendFusedAllanCurves(fromFilters, recording, *swing.array, 1e4, {});
    ASSERT_EQ(fromResult.size(), 2U);
    ASSERT_EQ(fromFilters.size(), 2U);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(fromResult[i].label, fromFilters[i].label);
        EXPECT_EQ(fromResult[i].curve.tauS, fromFilters[i].curve.tauS);
        EXPECT_EQ(fromResult[i].curve.adevDps, fromFilters[i].curve.adevDps);
    }
}

// The x and y of the samples a summary's envelope names, read through the view, in order.
std::vector<std::pair<double, double>> envelopePoints(const SeriesSummary& summary,
                                                      const SeriesView& view) {
    std::vector<std::pair<double, double>> points;
    summary.forEachEnvelopeSample(view, 0, view.count, [&](std::ptrdiff_t i) {
        points.emplace_back(view.xAt(i), view.yAt(i));
    });
    return points;
}

TEST(SeriesSummary, EqualsABruteForceEnvelopeForEveryKindOfView) {
    // 1000 samples (a partial last bin) of a 3-row matrix with NaN, infinities, ties, a
    // non-finite time stamp, a bin without a finite sample, one with a single finite sample and
    // a constant one; viewed plainly, as a strided row and minus a subtrahend.
    constexpr std::ptrdiff_t n = 1000;
    Eigen::VectorXd timeS = Eigen::VectorXd::LinSpaced(n, 0.0, 99.9);
    timeS(70) = std::nan("");
    Eigen::MatrixXd rows(3, n);
    Eigen::VectorXd subtrahend(n);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        for (Eigen::Index r = 0; r < 3; ++r) {
            rows(r, i) = std::round(10.0 * std::sin(0.37 * static_cast<double>(i) +
                                                    static_cast<double>(r))) /
                         4.0;
        }
        subtrahend(i) = 0.01 * static_cast<double>(i % 7);
    }
    rows(1, 5) = std::nan("");
    rows(1, 130) = std::numeric_limits<double>::infinity();
    for (std::ptrdiff_t i = 192; i < 320; ++i) {
        rows(1, i) = i == 300 ? 1.5 : std::nan(""); // a bin without, one with one finite sample
    }
    for (std::ptrdiff_t i = 320; i < 384; ++i) {
        rows(1, i) = 2.5; // both extremes are the bin's first sample
    }
    const auto expectBruteForceOf = [&](const SeriesSummaryPtr& summary, const SeriesView& view,
                                        const auto& yAt) {
        std::vector<std::pair<double, double>> points;
        double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
        ASSERT_EQ(summary->envelope.size(), static_cast<std::size_t>((n + 63) / 64));
        EXPECT_TRUE(summary->envelopeCovers(n));
        for (std::ptrdiff_t bin = 0; bin < n; bin += 64) {
            const EnvelopeBin& made = summary->envelope[static_cast<std::size_t>(bin / 64)];
            std::vector<std::ptrdiff_t> finite;
            for (std::ptrdiff_t i = bin; i < std::min(bin + 64, n); ++i) {
                if (std::isfinite(yAt(i)) && std::isfinite(timeS(i))) {
                    finite.push_back(i);
                }
            }
            if (finite.empty()) {
                EXPECT_TRUE(made.empty()) << bin;
                continue;
            }
            std::ptrdiff_t low = finite.front(), high = finite.front();
            for (const std::ptrdiff_t i : finite) {
                low = yAt(i) < yAt(low) ? i : low; // the first of equal lowest values
                high = yAt(i) > yAt(high) ? i : high;
            }
            EXPECT_EQ(made.earlier, std::min(low, high) - bin) << bin;
            EXPECT_EQ(made.later, std::max(low, high) - bin) << bin;
            points.emplace_back(timeS(std::min(low, high)), yAt(std::min(low, high)));
            if (low != high) {
                points.emplace_back(timeS(std::max(low, high)), yAt(std::max(low, high)));
            }
            minX = std::min(minX, timeS(finite.front()));
            maxX = std::max(maxX, timeS(finite.back()));
            minY = std::min(minY, yAt(low));
            maxY = std::max(maxY, yAt(high));
        }
        // The samples it names, read through the view, are the brute force's, bit for bit.
        EXPECT_EQ(envelopePoints(*summary, view), points);
        EXPECT_FALSE(summary->bounds.empty);
        EXPECT_EQ(summary->bounds.minX, minX);
        EXPECT_EQ(summary->bounds.maxX, maxX);
        EXPECT_EQ(summary->bounds.minY, minY);
        EXPECT_EQ(summary->bounds.maxY, maxY);
    };
    // Whole, and as a filter's output is summarised while written: block ends of 128, 192
    // (the all-NaN bin), 640 and the series' end.
    const auto expectBruteForce = [&](const SeriesView& view, const auto& yAt) {
        expectBruteForceOf(summarize(view), view, yAt);
        SummaryBuilder builder(view);
        for (const std::ptrdiff_t end : {std::ptrdiff_t{128}, std::ptrdiff_t{192},
                                         std::ptrdiff_t{192}, std::ptrdiff_t{640}, n}) {
            builder.extend(end);
            EXPECT_EQ(builder.end(), end);
        }
        expectBruteForceOf(builder.take(), view, yAt);
    };
    const Eigen::VectorXd plain = rows.row(1).transpose();
    expectBruteForce(SeriesView{nullptr, timeS.data(), plain.data(), n, 1},
                     [&](std::ptrdiff_t i) { return plain(i); });
    expectBruteForce(SeriesView{nullptr, timeS.data(), rows.data() + 1, n, 3},
                     [&](std::ptrdiff_t i) { return rows(1, i); });
    expectBruteForce(SeriesView{nullptr, timeS.data(), rows.data() + 2, n, 3, subtrahend.data()},
                     [&](std::ptrdiff_t i) { return rows(2, i) - subtrahend(i); });
    // The rows summarised together (on every core) are each row's own summary.
    const std::vector<SeriesSummaryPtr> all = summarizeRows(timeS, rows);
    ASSERT_EQ(all.size(), 3U);
    for (Eigen::Index r = 0; r < 3; ++r) {
        const SeriesView row{nullptr, timeS.data(), rows.data() + r, n, 3};
        EXPECT_EQ(envelopePoints(*all[static_cast<std::size_t>(r)], row),
                  envelopePoints(*summarize(row), row));
    }
}

TEST(SeriesSummary, EmptyAndOneSampleBinsAndAPartialLastBinRoundTrip) {
    // Bin 0 without a finite sample; bin 1 with one, at offset 17; bin 2 constant (its first
    // sample is both extremes); a last bin of 5 samples, highest at offset 1, lowest at 3.
    constexpr std::ptrdiff_t n = 3 * 64 + 5;
    const double nan = std::nan("");
    std::vector<double> timeS(n);
    std::vector<double> y(n, nan);
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        timeS[static_cast<std::size_t>(i)] = 0.5 * static_cast<double>(i);
    }
    y[64 + 17] = -3.0;
    std::fill(y.begin() + 128, y.begin() + 192, 7.25);
    const std::vector<double> last = {0.0, 4.0, 1.0, -2.0, 0.5};
    std::copy(last.begin(), last.end(), y.begin() + 192);
    const SeriesView view = SeriesView::owning(timeS, y);
    const SeriesSummaryPtr summary = summarize(view);

    ASSERT_EQ(summary->envelope.size(), 4U);
    EXPECT_TRUE(summary->envelopeCovers(n));
    EXPECT_FALSE(summary->envelopeCovers(n + 64)); // another view's bins
    EXPECT_TRUE(summary->envelope[0].empty());
    EXPECT_EQ(summary->envelope[1].earlier, 17);
    EXPECT_EQ(summary->envelope[1].later, 17);
    EXPECT_EQ(summary->envelope[2].earlier, 0);
    EXPECT_EQ(summary->envelope[2].later, 0);
    EXPECT_EQ(summary->envelope[3].earlier, 1);
    EXPECT_EQ(summary->envelope[3].later, 3);
    const std::vector<std::pair<double, double>> expected = {
        {0.5 * 81, -3.0}, {0.5 * 128, 7.25}, {0.5 * 193, 4.0}, {0.5 * 195, -2.0}};
    EXPECT_EQ(envelopePoints(*summary, view), expected);
    EXPECT_EQ(summary->bounds.minX, 0.5 * 81);
    EXPECT_EQ(summary->bounds.maxX, 0.5 * 196);
    EXPECT_EQ(summary->bounds.minY, -3.0);
    EXPECT_EQ(summary->bounds.maxY, 7.25);

    // The neighbours a plot takes beyond its visible samples skip the empty bin.
    EXPECT_EQ(summary->envelopeSampleBefore(81), -1);
    EXPECT_EQ(summary->envelopeSampleBefore(82), 81);
    EXPECT_EQ(summary->envelopeSampleBefore(192), 128);
    EXPECT_EQ(summary->envelopeSampleBefore(195), 193);
    EXPECT_EQ(summary->envelopeSampleBefore(n), 195);
    EXPECT_EQ(summary->envelopeSampleFrom(0), 81);
    EXPECT_EQ(summary->envelopeSampleFrom(82), 128);
    EXPECT_EQ(summary->envelopeSampleFrom(194), 195);
    EXPECT_EQ(summary->envelopeSampleFrom(196), -1);
    // A range inside bins: only its own samples.
    std::vector<std::ptrdiff_t> inside;
    summary->forEachEnvelopeSample(view, 81, 194, [&](std::ptrdiff_t i) { inside.push_back(i); });
    EXPECT_EQ(inside, (std::vector<std::ptrdiff_t>{81, 128, 193}));
}

TEST(SeriesSummary, ABuilderRefusesEndsThatSplitABinOrGoBack) {
    const Eigen::VectorXd timeS = Eigen::VectorXd::LinSpaced(200, 0.0, 1.99);
    SummaryBuilder builder(SeriesView{nullptr, timeS.data(), timeS.data(), 200, 1});
    EXPECT_THROW(builder.extend(100), std::invalid_argument); // not a multiple of 64
    builder.extend(128);
    EXPECT_THROW(builder.extend(64), std::invalid_argument);  // back
    EXPECT_THROW(builder.extend(256), std::invalid_argument); // beyond the 200 samples
    builder.extend(200);
    const SeriesSummaryPtr summary = builder.take();
    ASSERT_EQ(summary->envelope.size(), 4U); // 4 bins, their first and last sample (ascending)
    EXPECT_EQ(summary->envelope.back().earlier, 0);
    EXPECT_EQ(summary->envelope.back().later, 199 - 192);
    EXPECT_EQ(summary->bounds.maxY, timeS(199));
}

// The summaries made as a series is written have the bins and bits of summarising it whole.
void expectSameSummary(const SeriesSummary& made, const SeriesSummary& whole) {
    ASSERT_EQ(made.envelope.size(), whole.envelope.size());
    for (std::size_t b = 0; b < whole.envelope.size(); ++b) {
        ASSERT_EQ(made.envelope[b].earlier, whole.envelope[b].earlier) << b;
        ASSERT_EQ(made.envelope[b].later, whole.envelope[b].later) << b;
    }
    EXPECT_EQ(made.bounds.minY, whole.bounds.minY);
    EXPECT_EQ(made.bounds.maxY, whole.bounds.maxY);
    EXPECT_EQ(made.bounds.minX, whole.bounds.minX);
    EXPECT_EQ(made.bounds.maxX, whole.bounds.maxX);
}

TEST(FusionComputation, TheDirectSummariesMadeBesideTheFilterAreThoseOfTheWholeSeries) {
    // An hour at 200 Hz: 44 filter blocks of 16384 samples, the last one partial.
    const FusionRequest request = vgyro::test::longStaticRequest();
    FusionComputation computation;
    for (const double qOmega : {1e4, 3e2}) {
        FusionRequest moved = request;
        moved.qOmega = qOmega;
        moved.reference.kind = ReferenceSignal::constant(0.0); // static: the rate is zero
        const FusionResultPtr result = computation.run(moved, 1, {});
        const Recording& recording = *request.recording;
        const Eigen::VectorXd errorDps = *result->directDps - *result->referenceDps;
        expectSameSummary(*result->summaries.directDps,
                          *summarize(recording.timeS, *result->directDps));
        expectSameSummary(*result->summaries.directErrorDps, *summarize(recording.timeS, errorDps));
        // And the bounds are those of the series (an independent reduction).
        EXPECT_EQ(result->summaries.directErrorDps->bounds.maxY, errorDps.maxCoeff());
        EXPECT_EQ(result->summaries.directDps->bounds.minY, result->directDps->minCoeff());
    }
}

TEST(FusionComputation, TheAdaptiveSummariesMadeBesideItsBankAreThoseOfTheWholeSeries) {
    FusionRequest request = vgyro::test::longStaticRequest(); // 44 blocks, the last partial
    request.adaptive = AdaptiveOptions{};
    for (const bool withReference : {true, false}) {
        request.reference.kind =
            withReference ? ReferenceSignal::constant(0.25) : ReferenceSignal::none();
        const FusionResultPtr result = FusionComputation().run(request, 1, {});
        const Recording& recording = *request.recording;
        expectSameSummary(*result->summaries.adaptiveDps,
                          *summarize(recording.timeS, *result->adaptiveDps));
        const Eigen::VectorXf& q = *result->adaptiveQOmegaDegH;
        expectSameSummary(
            *result->summaries.adaptiveQOmegaDegH,
            *summarize(SeriesView::ofFloats(nullptr, recording.timeS.ref(), q.data(), q.size())));
        EXPECT_EQ(result->summaries.adaptiveQOmegaDegH->bounds.maxY,
                  result->adaptiveQOmegaDegH->maxCoeff());
        if (!withReference) {
            EXPECT_EQ(result->summaries.adaptiveErrorDps, nullptr);
            continue;
        }
        const Eigen::VectorXd errorDps = result->adaptiveDps->array() - 0.25;
        expectSameSummary(*result->summaries.adaptiveErrorDps,
                          *summarize(recording.timeS, errorDps));
        EXPECT_EQ(result->summaries.adaptiveErrorDps->bounds.minY, errorDps.minCoeff());
    }
}

TEST(FusionComputation, MovingQOmegaReRunsTheDirectModelOnly) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr first = computation.run(swing.request(1e4), 1, {});
    const FusionResultPtr second = computation.run(swing.request(1e3), 2, {});
    EXPECT_TRUE(second->differencingDps == first->differencingDps); // the same buffer
    EXPECT_TRUE(second->directDps != first->directDps);
    EXPECT_TRUE(rowLabelled(second->report, "direct").error->errorStdDps !=
                rowLabelled(first->report, "direct").error->errorStdDps);
    EXPECT_EQ(rowLabelled(second->report, "differencing").error->errorStdDps,
              rowLabelled(first->report, "differencing").error->errorStdDps);
    // The Bode plot: the current curve moves with q_omega, a faint decade either side.
    const auto current = [](const FusionResult& r) {
        for (const BodeSeries& s : r.bode) {
            if (s.current) {
                return s;
            }
        }
        throw std::runtime_error("no current Bode curve");
    };
    EXPECT_EQ(current(*second).qOmega.value(), 1e3);
    EXPECT_TRUE(current(*second).curve.magnitudeDb != current(*first).curve.magnitudeDb);
    EXPECT_TRUE(second->bode.size() == 2 * FusionComputation::kNeighbourDecades + 2);
    // A lower q_omega follows the rate more slowly: a narrower bandwidth.
    EXPECT_TRUE(first->bandwidth.hz.has_value() && second->bandwidth.hz.has_value());
    EXPECT_TRUE(*second->bandwidth.hz < *first->bandwidth.hz);
}

TEST(FusionComputation, EverySeriesComesWithItsPlotSummary) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr first = computation.run(swing.request(1e4), 1, {});
    const Recording& recording = *swing.recording;
    const auto expectBounds = [&](const SeriesSummaryPtr& summary, const auto& values) {
        ASSERT_NE(summary, nullptr);
        EXPECT_FALSE(summary->bounds.empty);
        EXPECT_EQ(summary->bounds.minX, recording.timeS(0));
        EXPECT_EQ(summary->bounds.maxX, recording.timeS(recording.sampleCount() - 1));
        EXPECT_EQ(summary->bounds.minY, values.minCoeff());
        EXPECT_EQ(summary->bounds.maxY, values.maxCoeff());
    };
    const FusionSummaries& summaries = first->summaries;
    expectBounds(summaries.directDps, *first->directDps);
    expectBounds(summaries.differencingDps, *first->differencingDps);
    expectBounds(summaries.referenceDps, *first->referenceDps);
    expectBounds(summaries.directErrorDps, *first->directDps - *recording.referenceDps);
    expectBounds(summaries.differencingErrorDps, *first->differencingDps - *recording.referenceDps);
    EXPECT_EQ(static_cast<int>(summaries.gyroErrorsDps.size()), recording.gyroCount());
    for (int gyro = 0; gyro < recording.gyroCount(); ++gyro) {
        const Eigen::VectorXd errorDps =
            recording.ratesDps.row(gyro).transpose() - *recording.referenceDps;
        expectBounds(summaries.gyroErrorsDps[static_cast<std::size_t>(gyro)], errorDps);
    }
    // A q_omega move summarises the new direct series only.
    const FusionResultPtr second = computation.run(swing.request(1e6), 2, {});
    EXPECT_TRUE(second->summaries.differencingDps == summaries.differencingDps);
    EXPECT_TRUE(second->summaries.gyroErrorsDps == summaries.gyroErrorsDps);
    EXPECT_TRUE(second->summaries.directDps != summaries.directDps);
    expectBounds(second->summaries.directDps, *second->directDps);
}

TEST(FusionComputation, ASpanChangeReusesBothEstimates) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr whole = computation.run(swing.request(1e4), 1, {});
    FusionRequest zoomed = swing.request(1e4);
    zoomed.statisticsSpan = SampleSpan{1000, 2000};
    const FusionResultPtr part = computation.run(zoomed, 2, {});
    EXPECT_TRUE(part->directDps == whole->directDps);
    EXPECT_TRUE(part->differencingDps == whole->differencingDps);
    EXPECT_TRUE(part->summaries.directErrorDps == whole->summaries.directErrorDps);
    EXPECT_EQ(rowLabelled(part->report, "direct").error->sampleCount, std::size_t{2000});
    // A new data revision runs both again.
    FusionRequest changed = swing.request(1e4);
    changed.dataRevision = 2;
    EXPECT_TRUE(computation.run(changed, 3, {})->differencingDps != whole->differencingDps);
}

TEST(FusionComputation, KeptRowsEqualAFreshRunAfterQOmegaSpanAndReferenceMoves) {
    // The differencing and adaptive rows are kept while their estimates stay; every report
    // must still be the one a computation without history makes.
    const Swing swing;
    FusionComputation computation;
    std::vector<FusionRequest> requests;
    FusionRequest first = swing.request(1e4);
    first.adaptive = AdaptiveOptions{};
    requests.push_back(first);
    FusionRequest moved = first;
    moved.qOmega = 1e3;
    requests.push_back(moved);
    FusionRequest zoomed = moved;
    zoomed.statisticsSpan = SampleSpan{1000, 2000};
    requests.push_back(zoomed);
    FusionRequest constant = zoomed;
    constant.reference.kind = ReferenceSignal::constant(0.0);
    requests.push_back(constant);
    FusionRequest backToTheColumn = moved;
    backToTheColumn.qOmega = 1e5;
    requests.push_back(backToTheColumn);
    std::uint64_t generation = 0;
    for (const FusionRequest& request : requests) {
        const FusionResultPtr kept = computation.run(request, ++generation, {});
        const FusionResultPtr fresh = FusionComputation().run(request, generation, {});
        ASSERT_EQ(kept->report.rows.size(), fresh->report.rows.size());
        for (std::size_t i = 0; i < fresh->report.rows.size(); ++i) {
            const EstimateRow& a = kept->report.rows[i];
            const EstimateRow& b = fresh->report.rows[i];
            EXPECT_EQ(a.label, b.label);
            EXPECT_EQ(a.meanDps, b.meanDps) << a.label;
            ASSERT_EQ(a.error.has_value(), b.error.has_value());
            if (b.error) {
                EXPECT_EQ(a.error->errorStdDps, b.error->errorStdDps) << a.label;
                EXPECT_EQ(a.error->rmsErrorDps, b.error->rmsErrorDps) << a.label;
                EXPECT_EQ(a.error->sampleCount, b.error->sampleCount) << a.label;
            }
            EXPECT_EQ(a.reductionVsMean, b.reductionVsMean) << a.label;
        }
    }
}

TEST(FusionComputation, BadRequestsFailWithAReason) {
    const Swing swing;
    FusionComputation computation;
    FusionRequest request = swing.request(-1.0);
    EXPECT_THROW(computation.run(request, 1, {}), std::invalid_argument);
    request = swing.request(1e4);
    request.array = std::make_shared<const GyroArrayModel>(
        GyroArrayModel::identical(3, swing.array->fsHz(), 6.2, 100.0));
    EXPECT_THROW(computation.run(request, 2, {}), std::invalid_argument);
}

TEST(FusionComputation, ARunSupersededFromAnotherThreadLeavesTheComputationUsable) {
    // Long enough for a flag set from another thread to land while both models run (the
    // differencing one on a thread of its own).
    const FusionRequest request = vgyro::test::longStaticRequest();

    std::atomic<int> checks{0};
    std::atomic<bool> newer{false};
    std::thread gui([&] {
        while (checks.load() < 3) {
            std::this_thread::yield();
        }
        newer = true; // as a newer request does, from the thread that submits it
    });
    FusionComputation computation;
    const auto superseded = [&] {
        ++checks;
        return newer.load();
    };
    EXPECT_THROW(computation.run(request, 1, superseded), FusionSuperseded);
    gui.join();

    // The same computation carries on as a fresh one would.
    const FusionResultPtr again = computation.run(request, 2, {});
    const FusionResultPtr fresh = FusionComputation().run(request, 3, {});
    EXPECT_TRUE(*again->directDps == *fresh->directDps);
    EXPECT_TRUE(*again->differencingDps == *fresh->differencingDps);
    EXPECT_EQ(rowLabelled(again->report, "direct").meanDps,
              rowLabelled(fresh->report, "direct").meanDps);
}

namespace {

// The samples first .. first + count - 1 of a recording as a live block.
LiveBlock blockOf(const Recording& recording, Eigen::Index first, Eigen::Index count) {
    LiveBlock block;
    block.timeS = recording.timeS.segment(first, count).values();
    block.ratesDps = recording.ratesDps.middleCols(first, count);
    if (recording.referenceDps) {
        block.referenceDps = recording.referenceDps->segment(first, count);
    }
    for (Eigen::Index k = first; k < first + count; ++k) {
        block.sampleIndex.push_back(static_cast<std::uint64_t>(k));
    }
    return block;
}

// Feeds the whole recording to the live computation in blocks of uneven sizes.
void stream(LiveComputation& live, const Recording& recording) {
    const Eigen::Index sizes[] = {1, 7, 300, 64, 2048, 13};
    Eigen::Index first = 0;
    for (std::size_t i = 0; first < recording.sampleCount(); ++i) {
        const Eigen::Index count = std::min(sizes[i % 6], recording.sampleCount() - first);
        live.append({blockOf(recording, first, count)});
        live.filterPending();
        first += count;
    }
}

// The "# " comment lines of a CSV file and its header line; `in` is left at the data.
std::pair<std::vector<std::string>, std::string> readCsvHead(std::ifstream& in) {
    std::vector<std::string> comments;
    for (std::string line; std::getline(in, line);) {
        if (!line.starts_with("# ")) {
            return {comments, line};
        }
        comments.push_back(line);
    }
    return {comments, {}};
}

template <typename Vector> double maxAbsDifference(const Vector& a, const Vector& b) {
    return static_cast<double>((a - b).cwiseAbs().maxCoeff());
}

FusionRequest adaptiveRequest(const Swing& swing, double qOmega) {
    FusionRequest request = swing.request(qOmega);
    request.adaptive = AdaptiveOptions{};
    return request;
}

// The 1-sigma of estimate - reference, computed here from its definition (population form).
double errorSigmaDps(const Eigen::VectorXd& estimateDps, const Eigen::VectorXd& referenceDps) {
    const Eigen::ArrayXd error = (estimateDps - referenceDps).array();
    return std::sqrt((error - error.mean()).square().mean());
}

} // namespace

TEST(LiveComputation, BlocksGiveTheBatchFiltersEstimates) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    LiveComputation live;
    // The model comes with the shape: the first samples wait in the history.
    live.append({blockOf(recording, 0, LiveComputation::kShapeSamples)});
    ASSERT_TRUE(live.shape().has_value());
    EXPECT_EQ(live.shape()->gyroCount, recording.gyroCount());
    EXPECT_NEAR(live.shape()->fsHz, recording.fsHz, 1e-9 * recording.fsHz);
    live.configure(*swing.array, {}, 1e4);
    live.setWindowS(recording.durationS() + 1.0); // the whole stream in one frame
    live.setReference({ReferenceSignal::recordingColumn()});
    const Recording rest =
        slice(recording, {LiveComputation::kShapeSamples,
                          recording.sampleCount() - LiveComputation::kShapeSamples});
    stream(live, rest);
    ASSERT_TRUE(live.publishFrame(false));
    EXPECT_FALSE(live.publishFrame(false)); // nothing new since

    const FusionResultPtr frame = live.latestFrame().samples;
    ASSERT_NE(frame, nullptr);
    ASSERT_EQ(frame->directDps->size(), recording.sampleCount());
    DirectFilter direct(*swing.array, 1e4, {});
    DifferencingFilter differencing(*swing.array, {});
    EXPECT_LE(maxAbsDifference(*frame->directDps, runFilter(direct, recording)), 1e-9);
    EXPECT_LE(maxAbsDifference(*frame->differencingDps, runFilter(differencing, recording)), 1e-9);
    ASSERT_FALSE(estimateErrorView(frame, FusedModel::Direct).empty());
    EXPECT_EQ(estimateErrorView(frame, FusedModel::Direct).yAt(100),
              (*frame->directDps)(100) - (*recording.referenceDps)(100));
    EXPECT_EQ(live.samplesReceived(), static_cast<std::uint64_t>(recording.sampleCount()));

    // The statistics of that frame are the batch report's over the same samples.
    const FusionResultPtr statistics = live.makeStatistics();
    ASSERT_NE(statistics, nullptr);
    FusionReportSpec spec{*swing.array, {}, ReferenceSignal::recordingColumn(), {1e4}, {}};
    const FusionReport batch = fusionReport(recording, spec);
    EXPECT_NEAR(rowLabelled(statistics->report, "direct").error->errorStdDps,
                rowLabelled(batch, "direct").error->errorStdDps, 1e-9);
    EXPECT_EQ(live.makeStatistics(), nullptr); // the same frame again: nothing new
}

TEST(LiveComputation, AQOmegaChangeIsKnownWhileTheWindowHoldsOlderEstimates) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    const Eigen::Index half = recording.sampleCount() / 2;
    LiveComputation live;
    live.append({blockOf(recording, 0, half)});
    live.configure(*swing.array, {}, 1e4);
    live.filterPending();
    EXPECT_EQ(live.qOmegaChangeWithin(recording), std::nullopt); // one q_omega so far

    live.setQOmega(100.0);
    live.append({blockOf(recording, half, recording.sampleCount() - half)});
    live.filterPending();
    // The first sample filtered with 100 deg/h is the second block's first.
    const LiveQOmegaChange change{recording.timeS[half], 1e4};
    EXPECT_EQ(live.qOmegaChangeWithin(recording), change);
    // A window that starts at or after that sample holds one q_omega only.
    EXPECT_EQ(live.qOmegaChangeWithin(slice(recording, {half, 10})), std::nullopt);
    EXPECT_EQ(live.qOmegaChangeWithin(slice(recording, {half - 1, 10})), change);

    // Re-filtered as a whole: one q_omega again.
    live.refilterHistory();
    live.filterPending();
    EXPECT_EQ(live.qOmegaChangeWithin(recording), std::nullopt);
}

TEST(LiveComputation, ABoardResetStartsANewSegmentWithFreshFilters) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    LiveComputation live;
    live.append({blockOf(recording, 0, LiveComputation::kShapeSamples)});
    live.configure(*swing.array, {}, 1e4);
    live.setWindowS(recording.durationS() + 1.0);
    live.setReference({ReferenceSignal::recordingColumn()});
    // Segment 1: the first 3000 samples, then a block of 500 more in which the board resets
    // after 200: the rest of that block is the recording again from its start (time 0).
    const Eigen::Index before = 3000;
    stream(live, slice(recording,
                       {LiveComputation::kShapeSamples, before - LiveComputation::kShapeSamples}));
    ASSERT_TRUE(live.publishFrame(false));
    EXPECT_EQ(live.segment().number, 1);
    const LiveBlock tailOfOld = blockOf(recording, before, 200);
    const LiveBlock headOfNew = blockOf(recording, 0, 300);
    LiveBlock block;
    block.timeS.resize(500);
    block.timeS << tailOfOld.timeS, headOfNew.timeS;
    block.ratesDps.resize(recording.gyroCount(), 500);
    block.ratesDps << tailOfOld.ratesDps, headOfNew.ratesDps;
    block.referenceDps = Eigen::VectorXd(500);
    *block.referenceDps << *tailOfOld.referenceDps, *headOfNew.referenceDps;
    block.sampleIndex = tailOfOld.sampleIndex;
    block.sampleIndex.insert(block.sampleIndex.end(), headOfNew.sampleIndex.begin(),
                             headOfNew.sampleIndex.end());
    const double resetAfterS = recording.timeS(before + 199);
    block.segmentStarts = {{200, resetAfterS}};
    live.append({block});
    EXPECT_EQ(live.latestFrame().samples, nullptr); // the old segment's frame is gone
    EXPECT_EQ(live.segment().number, 2);
    EXPECT_EQ(live.segment().resetAfterS, resetAfterS);
    live.filterPending();
    const Eigen::Index newCount = 4000;
    stream(live, slice(recording, {300, newCount - 300}));
    ASSERT_TRUE(live.publishFrame(false));

    // The frame holds segment 2 alone, filtered from a fresh start: the batch filters over
    // the recording's first 4000 samples, not a continuation of segment 1.
    const FusionResultPtr frame = live.latestFrame().samples;
    ASSERT_NE(frame, nullptr);
    ASSERT_EQ(frame->directDps->size(), newCount);
    EXPECT_EQ(frame->request.recording->timeS(0), 0.0);
    const Recording segment2 = slice(recording, {0, newCount});
    DirectFilter direct(*swing.array, 1e4, {});
    DifferencingFilter differencing(*swing.array, {});
    EXPECT_LE(maxAbsDifference(*frame->directDps, runFilter(direct, segment2)), 1e-9);
    EXPECT_LE(maxAbsDifference(*frame->differencingDps, runFilter(differencing, segment2)), 1e-9);
    // The statistics are those of segment 2 alone.
    const FusionResultPtr statistics = live.makeStatistics();
    ASSERT_NE(statistics, nullptr);
    EXPECT_EQ(statistics->request.recording->sampleCount(), newCount);
    FusionReportSpec spec{*swing.array, {}, ReferenceSignal::recordingColumn(), {1e4}, {}};
    const FusionReport batch = fusionReport(segment2, spec);
    EXPECT_NEAR(rowLabelled(statistics->report, "direct").error->errorStdDps,
                rowLabelled(batch, "direct").error->errorStdDps, 1e-9);
    EXPECT_EQ(live.samplesReceived(), static_cast<std::uint64_t>(before + 200 + newCount));
}

TEST(LiveComputation, TheAdaptiveModelRunsIncrementallyToo) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    LiveComputation live;
    live.configure(*swing.array, {}, 1e4);
    AdaptiveOptions options;
    options.switchRatePerS = 0.5;
    live.setAdaptive(options);
    live.setWindowS(recording.durationS() + 1.0);
    live.setReference({ReferenceSignal::recordingColumn()});
    stream(live, recording);
    ASSERT_TRUE(live.publishFrame(false));
    const FusionResultPtr frame = live.latestFrame().samples;
    ASSERT_NE(frame->adaptiveDps, nullptr);
    ASSERT_EQ(frame->adaptiveDps->size(), recording.sampleCount());
    AdaptiveDirectFilter batch(*swing.array, options, {});
    Eigen::VectorXd estimateDps(recording.sampleCount());
    Eigen::VectorXf qOmegaDegH(recording.sampleCount());
    batch.process(recording.ratesDps, estimateDps, qOmegaDegH);
    // Blocks of any size give the filter's bits (docs/adaptive-model.md).
    EXPECT_EQ(maxAbsDifference(*frame->adaptiveDps, estimateDps), 0.0);
    EXPECT_EQ(maxAbsDifference(*frame->adaptiveQOmegaDegH, qOmegaDegH), 0.0);
    ASSERT_FALSE(estimateErrorView(frame, FusedModel::Adaptive).empty());
    EXPECT_EQ(estimateErrorView(frame, FusedModel::Adaptive).yAt(50),
              estimateDps(50) - (*recording.referenceDps)(50));
    EXPECT_EQ(frame->request.adaptive, options);

    const FusionResultPtr statistics = live.makeStatistics();
    ASSERT_NE(statistics, nullptr);
    EXPECT_NEAR(rowLabelled(statistics->report, "adaptive").error->errorStdDps,
                errorSigmaDps(estimateDps, *recording.referenceDps), 1e-12);

    // Switched off: the history is filtered again without it.
    live.setAdaptive(std::nullopt);
    live.filterPending();
    ASSERT_TRUE(live.publishFrame(false));
    EXPECT_EQ(live.latestFrame().samples->adaptiveDps, nullptr);
    EXPECT_FALSE(live.latestFrame().samples->request.adaptive.has_value());
    EXPECT_THROW(live.setAdaptive(AdaptiveOptions{0.0, 1.0, 2, 0.1}), std::invalid_argument);
}

TEST(LiveComputation, SettersFromAnotherThreadWhileTheFiltersRun) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    LiveComputation live;
    live.append({blockOf(recording, 0, LiveComputation::kShapeSamples)});
    live.configure(*swing.array, {}, 1e4);
    std::atomic<bool> done{false};
    std::thread gui([&] {
        // A few re-filters only: each one restarts the filtering of the whole history, so a
        // request in every pass would never let the stream finish (on a slow, sanitized build).
        constexpr int kRefilters = 4 * 96;
        for (int i = 0; !done.load(); ++i) {
            live.setQOmega(i % 2 ? 1e3 : 1e5);
            live.setPlotColumns(100 + i % 50);
            (void)live.latestFrame();
            if (i < kRefilters && i % 64 == 0) {
                live.refilterHistory();
            }
            if (i < kRefilters && i % 96 == 0) {
                live.setAdaptive(i % 192 == 0 ? std::optional(AdaptiveOptions{}) : std::nullopt);
            }
            std::this_thread::yield();
        }
    });
    stream(live, slice(recording, {LiveComputation::kShapeSamples,
                                   recording.sampleCount() - LiveComputation::kShapeSamples}));
    live.publishFrame(true);
    done = true;
    gui.join();
    live.filterPending(); // what a refilter left to do
    live.publishFrame(false);
    const FusionResultPtr frame = live.latestFrame().samples;
    ASSERT_NE(frame, nullptr);
    EXPECT_TRUE(frame->directDps->allFinite());
}

TEST(ResultFiles, FusedCsvHasEveryColumnAndTheProvenance) {
    const Swing swing;
    FusionComputation computation;
    const std::vector<FusionResultPtr> results = {computation.run(swing.request(1e4), 1, {}),
                                                  computation.run(swing.request(1e6), 2, {})};
    const std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) / "vgyro_fused_test.csv";
    writeFusedCsv(path.string(), results, "swing.csv", SampleSpan{10, 20});
    std::ifstream in(path);
    const auto [comments, header] = readCsvHead(in);
    EXPECT_TRUE(comments.front().starts_with("# vgyro fused rates [deg/s], written 20"));
    EXPECT_NE(std::find(comments.begin(), comments.end(), "# q_omega_deg_per_h=10000,1e+06"),
              comments.end());
    EXPECT_EQ(header, "time_s,reference_dps,direct_q10000_dps,direct_q1e+06_dps,"
                      "differencing_dps,mean_of_gyros_dps,direct_q10000_error_dps,"
                      "direct_q1e+06_error_dps,differencing_error_dps");
    // The values read back exactly (shortest round-trip text), the span's samples only.
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) {
            row.push_back(std::strtod(field.c_str(), nullptr));
        }
        rows.push_back(row);
    }
    in.close();
    std::filesystem::remove(path);
    ASSERT_EQ(rows.size(), 20U);
    const Recording& recording = *swing.recording;
    EXPECT_EQ(rows[0][0], recording.timeS(10));
    EXPECT_EQ(rows[0][1], (*recording.referenceDps)(10));
    EXPECT_EQ(rows[5][2], (*results[0]->directDps)(15));
    EXPECT_EQ(rows[5][3], (*results[1]->directDps)(15));
    EXPECT_EQ(rows[19][4], (*results[0]->differencingDps)(29));
    EXPECT_DOUBLE_EQ(rows[0][5], recording.ratesDps.col(10).mean());
    EXPECT_EQ(rows[7][8], (*results[0]->differencingDps)(17) - (*recording.referenceDps)(17));
}

TEST(FusionComputation, TheAdaptiveSeriesIsTheFilterRunDirectly) {
    const Swing swing;
    const Recording& recording = *swing.recording;
    FusionComputation computation;
    const FusionResultPtr result = computation.run(adaptiveRequest(swing, 1e4), 1, {});
    ASSERT_NE(result->adaptiveDps, nullptr);
    ASSERT_NE(result->adaptiveQOmegaDegH, nullptr);

    // The filter in one block: the pipeline's blocks must give the same bits.
    AdaptiveDirectFilter filter(*swing.array, AdaptiveOptions{}, {});
    Eigen::VectorXd estimateDps(recording.sampleCount());
    Eigen::VectorXf qOmegaDegH(recording.sampleCount());
    filter.process(recording.ratesDps, estimateDps, qOmegaDegH);
    EXPECT_EQ(maxAbsDifference(*result->adaptiveDps, estimateDps), 0.0);
    EXPECT_EQ(maxAbsDifference(*result->adaptiveQOmegaDegH, qOmegaDegH), 0.0);

    const Eigen::Index k = recording.sampleCount() / 3;
    const SeriesView adaptiveError = estimateErrorView(result, FusedModel::Adaptive);
    ASSERT_EQ(adaptiveError.count, recording.sampleCount());
    EXPECT_EQ(adaptiveError.yAt(k), estimateDps(k) - (*recording.referenceDps)(k));
    const EstimateRow& row = rowLabelled(result->report, "adaptive");
    EXPECT_FALSE(row.qOmega.has_value());
    EXPECT_NEAR(row.error->errorStdDps, errorSigmaDps(estimateDps, *recording.referenceDps), 1e-12);
    // Its row has no bandwidth (not a linear filter), and a note says so.
    const auto position = std::find_if(result->report.rows.begin(), result->report.rows.end(),
                                       [](const EstimateRow& r) { return r.label == "adaptive"; });
    EXPECT_FALSE(
        result->report.bandwidthHz[static_cast<std::size_t>(position - result->report.rows.begin())]
            .has_value());
    EXPECT_TRUE(std::any_of(result->report.notes.begin(), result->report.notes.end(),
                            [](const std::string& note) { return note.starts_with("adaptive"); }));
    // Every adaptive series comes with its plot summary.
    ASSERT_NE(result->summaries.adaptiveQOmegaDegH, nullptr);
    EXPECT_EQ(result->summaries.adaptiveQOmegaDegH->bounds.maxY, qOmegaDegH.maxCoeff());
    EXPECT_EQ(result->summaries.adaptiveQOmegaDegH->bounds.minY, qOmegaDegH.minCoeff());
    EXPECT_NE(result->summaries.adaptiveDps, nullptr);
    EXPECT_NE(result->summaries.adaptiveErrorDps, nullptr);

    // Without the option the model does not run.
    const FusionResultPtr without = FusionComputation().run(swing.request(1e4), 1, {});
    EXPECT_EQ(without->adaptiveDps, nullptr);
    EXPECT_THROW(rowLabelled(without->report, "adaptive"), std::runtime_error);
}

TEST(FusionComputation, AQOmegaMoveDoesNotReRunTheAdaptiveModel) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr first = computation.run(adaptiveRequest(swing, 1e4), 1, {});
    const FusionResultPtr second = computation.run(adaptiveRequest(swing, 1e3), 2, {});
    EXPECT_TRUE(second->adaptiveDps == first->adaptiveDps); // the same buffer
    EXPECT_TRUE(second->adaptiveQOmegaDegH == first->adaptiveQOmegaDegH);
    EXPECT_TRUE(second->summaries.adaptiveErrorDps == first->summaries.adaptiveErrorDps);
    EXPECT_TRUE(second->directDps != first->directDps);

    // Other options re-run it, with their own result.
    FusionRequest other = adaptiveRequest(swing, 1e3);
    other.adaptive->switchRatePerS = 1.0;
    const FusionResultPtr third = computation.run(other, 3, {});
    EXPECT_TRUE(third->adaptiveDps != first->adaptiveDps);
    AdaptiveDirectFilter filter(*swing.array, *other.adaptive, {});
    EXPECT_EQ(maxAbsDifference(*third->adaptiveDps, runFilter(filter, *swing.recording)), 0.0);

    // Bad options fail with a reason before anything runs.
    other.adaptive->modelsPerDecade = 0;
    EXPECT_THROW(computation.run(other, 4, {}), std::invalid_argument);
}

TEST(ResultFiles, FusedCsvHasTheAdaptiveColumnsAndOptions) {
    const Swing swing;
    FusionComputation computation;
    const FusionResultPtr result = computation.run(adaptiveRequest(swing, 1e4), 1, {});
    const std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) / "vgyro_fused_adaptive_test.csv";
    writeFusedCsv(path.string(), {result}, "swing.csv", SampleSpan{40, 5});
    std::ifstream in(path);
    const auto [comments, header] = readCsvHead(in);
    EXPECT_NE(std::find(comments.begin(), comments.end(),
                        "# adaptive: q_omega bank 10 .. 1e+06 deg/h, 2 models per decade, "
                        "switch rate 0.1 /s"),
              comments.end());
    EXPECT_EQ(header, "time_s,reference_dps,direct_dps,differencing_dps,adaptive_dps,"
                      "adaptive_q_omega_deg_h,mean_of_gyros_dps,direct_error_dps,"
                      "differencing_error_dps,adaptive_error_dps");
    std::string line;
    std::getline(in, line); // sample 40
    in.close();
    std::filesystem::remove(path);
    std::vector<double> row;
    std::vector<std::string> texts;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
        row.push_back(std::strtod(field.c_str(), nullptr));
        texts.push_back(field);
    }
    ASSERT_EQ(row.size(), 10U);
    EXPECT_EQ(row[4], (*result->adaptiveDps)(40));
    // The float32 q_omega as a float's digits (at most 9 significant ones), which read back as
    // that float.
    EXPECT_EQ(std::strtof(texts[5].c_str(), nullptr), (*result->adaptiveQOmegaDegH)(40));
    const std::string digits = texts[5].substr(0, texts[5].find_first_of("eE"));
    EXPECT_LE(std::count_if(digits.begin(), digits.end(), [](char c) { return std::isdigit(c); }),
              9)
        << texts[5];
    EXPECT_EQ(row[9], (*result->adaptiveDps)(40) - (*swing.recording->referenceDps)(40));
}

TEST(Sweep, TheAdaptiveModelAddsItsRowAndOneModelRun) {
    const Swing swing;
    int runs = 0;
    const Table table =
        sweepTable(adaptiveRequest(swing, 1e4), {1e3, 1e5}, "swing.csv", {}, [&runs] { ++runs; });
    EXPECT_EQ(runs, 4); // two direct, the differencing and the adaptive model
    std::size_t row = table.rows().size();
    for (std::size_t r = 0; r < table.rows().size(); ++r) {
        row = table.displayText(r, 0) == "adaptive" ? r : row;
    }
    ASSERT_LT(row, table.rows().size());
    // Its 1-sigma error is the one of the filter run directly.
    const std::size_t sigma = static_cast<std::size_t>(
        std::find_if(table.columns().begin(), table.columns().end(),
                     [](const Table::Column& c) { return c.header == "1-sigma error [deg/s]"; }) -
        table.columns().begin());
    AdaptiveDirectFilter filter(*swing.array, AdaptiveOptions{}, {});
    const double expected =
        errorSigmaDps(runFilter(filter, *swing.recording), *swing.recording->referenceDps);
    EXPECT_NEAR(std::stod(table.displayText(row, sigma)), expected,
                1e-3 * expected); // the table rounds to 4
}

namespace {

// A result of the swing's request at qOmega with a direct estimate of `samples` values and
// the differencing estimate `shared` (the same buffer in every such result); no filter runs.
FusionResultPtr syntheticResult(const Swing& swing, double qOmega, Eigen::Index samples,
                                const std::shared_ptr<const Eigen::VectorXd>& shared) {
    auto result = std::make_shared<FusionResult>();
    result->request = swing.request(qOmega);
    result->directDps = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(samples));
    result->differencingDps = shared;
    return result;
}

} // namespace

TEST(FusionResultCache, AHitEqualsAFreshComputationOfTheSameInputs) {
    const Swing swing;
    FusionComputation computation;
    FusionResultCache cache;
    cache.insert(computation.run(swing.request(1e4), 1, {}));
    cache.insert(computation.run(swing.request(1e3), 2, {}));
    FusionRequest again = swing.request(1e4);
    again.array = std::make_shared<const GyroArrayModel>(*swing.array); // a new copy, same revision
    const FusionResultPtr cached = cache.find(again);
    ASSERT_TRUE(cached != nullptr);

    FusionComputation fresh; // nothing kept from the runs above
    const FusionResultPtr computed = fresh.run(again, 3, {});
    EXPECT_EQ(cached->request.qOmega, 1e4);
    EXPECT_TRUE(*cached->directDps == *computed->directDps);
    EXPECT_TRUE(*cached->differencingDps == *computed->differencingDps);
    EXPECT_TRUE(*cached->referenceDps == *computed->referenceDps);
    ASSERT_EQ(cached->report.rows.size(), computed->report.rows.size());
    for (std::size_t i = 0; i < computed->report.rows.size(); ++i) {
        EXPECT_EQ(cached->report.rows[i].label, computed->report.rows[i].label);
        ASSERT_TRUE(computed->report.rows[i].error.has_value());
        EXPECT_EQ(cached->report.rows[i].error->errorStdDps,
                  computed->report.rows[i].error->errorStdDps);
    }
    EXPECT_EQ(cached->bandwidth.hz, computed->bandwidth.hz);
    ASSERT_EQ(cached->bode.size(), computed->bode.size());
    for (std::size_t i = 0; i < computed->bode.size(); ++i) {
        EXPECT_EQ(cached->bode[i].label, computed->bode[i].label);
        EXPECT_TRUE(cached->bode[i].curve.magnitudeDb == computed->bode[i].curve.magnitudeDb);
    }
}

TEST(FusionResultCache, AnotherRecordingModelOrOptionMisses) {
    const Swing swing;
    FusionResultCache cache;
    const auto shared = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(10));
    cache.insert(syntheticResult(swing, 1e4, 10, shared));
    ASSERT_TRUE(cache.find(swing.request(1e4)) != nullptr);

    EXPECT_TRUE(cache.find(swing.request(std::nextafter(1e4, 2e4))) == nullptr);
    FusionRequest copyOfTheData = swing.request(1e4);
    copyOfTheData.recording = std::make_shared<const Recording>(*swing.recording);
    EXPECT_TRUE(cache.find(copyOfTheData) == nullptr); // equal values, another recording
    FusionRequest otherModel = swing.request(1e4);
    otherModel.dataRevision = 2; // the array model or the filter options changed
    EXPECT_TRUE(cache.find(otherModel) == nullptr);
    FusionRequest otherReference = swing.request(1e4);
    otherReference.reference.kind = ReferenceSignal::none();
    EXPECT_TRUE(cache.find(otherReference) == nullptr);
    FusionRequest zoomed = swing.request(1e4);
    zoomed.statisticsSpan = SampleSpan{0, 100};
    EXPECT_TRUE(cache.find(zoomed) == nullptr);
    FusionRequest adaptive = swing.request(1e4);
    adaptive.adaptive = AdaptiveOptions{};
    EXPECT_TRUE(cache.find(adaptive) == nullptr);
    EXPECT_EQ(cache.size(), 1U);
}

TEST(FusionResultCache, TheLeastRecentlyUsedIsEvictedFirst) {
    const Swing swing;
    FusionResultCache cache(3);
    const auto shared = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(10));
    for (const double q : {1.0, 2.0, 3.0}) {
        cache.insert(syntheticResult(swing, q, 10, shared));
    }
    ASSERT_TRUE(cache.find(swing.request(1.0)) != nullptr); // now the most recently used
    cache.insert(syntheticResult(swing, 4.0, 10, shared));
    EXPECT_EQ(cache.size(), 3U);
    EXPECT_TRUE(cache.find(swing.request(2.0)) == nullptr);
    for (const double q : {1.0, 3.0, 4.0}) {
        EXPECT_TRUE(cache.find(swing.request(q)) != nullptr) << q;
    }
}

TEST(FusionResultCache, TheByteBoundCountsSharedSeriesOnce) {
    const Swing swing;
    constexpr Eigen::Index samples = 1000;
    constexpr std::size_t seriesBytes = samples * sizeof(double);
    // The shared series and two direct estimates fit; a third estimate does not.
    FusionResultCache cache(16, 3 * seriesBytes);
    const auto shared = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(samples));
    cache.insert(syntheticResult(swing, 1.0, samples, shared));
    cache.insert(syntheticResult(swing, 2.0, samples, shared));
    EXPECT_EQ(cache.bytes(), 3 * seriesBytes);
    cache.insert(syntheticResult(swing, 3.0, samples, shared));
    EXPECT_EQ(cache.size(), 2U);
    EXPECT_EQ(cache.bytes(), 3 * seriesBytes);
    EXPECT_TRUE(cache.find(swing.request(1.0)) == nullptr);

    // The newest stays even alone over the bound: it is the result on screen.
    FusionResultCache tiny(16, seriesBytes);
    tiny.insert(syntheticResult(swing, 1.0, samples, shared));
    tiny.insert(syntheticResult(swing, 2.0, samples, shared));
    EXPECT_EQ(tiny.size(), 1U);
    EXPECT_TRUE(tiny.find(swing.request(2.0)) != nullptr);
}

TEST(FusionResultCache, ARealResultCountsItsEstimatesAndSummariesNotItsErrorsOrReference) {
    const Swing swing;
    FusionComputation computation;
    FusionResultCache cache;
    const FusionResultPtr result = computation.run(swing.request(1e4), 1, {});
    cache.insert(result);
    const Recording& recording = *swing.recording;
    const auto samples = static_cast<std::size_t>(recording.sampleCount());
    // Stored: the direct and the differencing estimate. The reference is the recording's
    // column and the errors are views: none of them is the cache's.
    const std::size_t series = 2 * samples * sizeof(double);
    // Every summary holds two 1-byte offsets per bin of 64 samples: the direct, differencing,
    // reference, two model errors and one error per gyro.
    const std::size_t bins = (samples + 63) / 64;
    const auto summaries = static_cast<std::size_t>(5 + recording.gyroCount());
    EXPECT_EQ(cache.bytes(), series + summaries * bins * 2);
}

TEST(FusionResultCache, AResultOfAnotherRecordingDropsTheOthers) {
    const Swing swing;
    const Swing other;
    FusionResultCache cache;
    const auto shared = std::make_shared<const Eigen::VectorXd>(Eigen::VectorXd::Zero(10));
    cache.insert(syntheticResult(swing, 1.0, 10, shared));
    cache.insert(syntheticResult(other, 1.0, 10, shared));
    EXPECT_EQ(cache.size(), 1U);
    EXPECT_TRUE(cache.find(swing.request(1.0)) == nullptr);
    EXPECT_TRUE(cache.find(other.request(1.0)) != nullptr);
}
