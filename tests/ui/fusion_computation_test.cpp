// The fusion computation behind the worker: results against the core's own report, what a
// q_omega or span move re-runs, the plot summaries, bad requests, and runs superseded from
// another thread while the differencing model runs on a thread of its own. Free of Qt's
// event loop, so it also runs under ThreadSanitizer.

#include "core/analysis/fusion_report.hpp"
#include "tests/ui/fusion_fixture.hpp"
#include "ui/fusion/fusion_computation.hpp"

#include <QtTest>
#include <atomic>
#include <memory>
#include <thread>

using namespace vgyro;
using namespace vgyro::ui;
using vgyro::ui::testing::rowLabelled;
using vgyro::ui::testing::Swing;

class FusionComputationTest : public QObject {
    Q_OBJECT

private slots:
    void tableMatchesTheCoreReport() {
        const Swing swing;
        FusionComputation computation;
        const FusionResultPtr result = computation.run(swing.request(1e4), 1, {});

        FusionReportSpec spec{*swing.array, {}, ReferenceSignal::recordingColumn(), {1e4}, {}};
        const FusionReport core = fusionReport(*swing.recording, spec);
        QCOMPARE(result->report.rows.size(), core.rows.size());
        for (std::size_t i = 0; i < core.rows.size(); ++i) {
            QCOMPARE(result->report.rows[i].label, core.rows[i].label);
            QCOMPARE(result->report.rows[i].error->errorStdDps, core.rows[i].error->errorStdDps);
            QCOMPARE(result->report.rows[i].meanDps, core.rows[i].meanDps);
        }
        QCOMPARE(result->bandwidth.hz.value(), core.bandwidthHz.front().value());
        QCOMPARE(result->dcGain, directDcGainTheory(*swing.array, 1e4));
        // Errors are estimate - reference, sample by sample.
        const Eigen::Index k = swing.recording->sampleCount() / 2;
        QCOMPARE((*result->directErrorDps)(k),
                 (*result->directDps)(k) - (*swing.recording->referenceDps)(k));
        QCOMPARE((*result->gyroErrorsDps)(2, k),
                 swing.recording->ratesDps(2, k) - (*swing.recording->referenceDps)(k));
    }

    void movingQOmegaReRunsTheDirectModelOnly() {
        const Swing swing;
        FusionComputation computation;
        const FusionResultPtr first = computation.run(swing.request(1e4), 1, {});
        const FusionResultPtr second = computation.run(swing.request(1e3), 2, {});
        QVERIFY(second->differencingDps == first->differencingDps); // the same buffer
        QVERIFY(second->directDps != first->directDps);
        QVERIFY(rowLabelled(second->report, "direct").error->errorStdDps !=
                rowLabelled(first->report, "direct").error->errorStdDps);
        QCOMPARE(rowLabelled(second->report, "differencing").error->errorStdDps,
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
        QCOMPARE(current(*second).qOmega.value(), 1e3);
        QVERIFY(current(*second).curve.magnitudeDb != current(*first).curve.magnitudeDb);
        QVERIFY(second->bode.size() == 2 * FusionComputation::kNeighbourDecades + 2);
        // A lower q_omega follows the rate more slowly: a narrower bandwidth.
        QVERIFY(first->bandwidth.hz.has_value() && second->bandwidth.hz.has_value());
        QVERIFY(*second->bandwidth.hz < *first->bandwidth.hz);
    }

    void everySeriesComesWithItsPlotSummary() {
        const Swing swing;
        FusionComputation computation;
        const FusionResultPtr first = computation.run(swing.request(1e4), 1, {});
        const Recording& recording = *swing.recording;
        const auto expectBounds = [&](const SeriesSummaryPtr& summary, const auto& values) {
            QVERIFY(summary != nullptr);
            QCOMPARE(summary->bounds.left(), recording.timeS(0));
            QCOMPARE(summary->bounds.right(), recording.timeS(recording.sampleCount() - 1));
            QCOMPARE(summary->bounds.top(), values.minCoeff());
            QCOMPARE(summary->bounds.bottom(), values.maxCoeff());
        };
        const FusionSummaries& summaries = first->summaries;
        expectBounds(summaries.directDps, *first->directDps);
        expectBounds(summaries.differencingDps, *first->differencingDps);
        expectBounds(summaries.referenceDps, *first->referenceDps);
        expectBounds(summaries.directErrorDps, *first->directErrorDps);
        expectBounds(summaries.differencingErrorDps, *first->differencingErrorDps);
        QCOMPARE(static_cast<int>(summaries.gyroErrorsDps.size()), recording.gyroCount());
        for (int gyro = 0; gyro < recording.gyroCount(); ++gyro) {
            expectBounds(summaries.gyroErrorsDps[static_cast<std::size_t>(gyro)],
                         first->gyroErrorsDps->row(gyro));
        }
        // A q_omega move summarises the new direct series only.
        const FusionResultPtr second = computation.run(swing.request(1e6), 2, {});
        QVERIFY(second->summaries.differencingDps == summaries.differencingDps);
        QVERIFY(second->summaries.gyroErrorsDps == summaries.gyroErrorsDps);
        QVERIFY(second->summaries.directDps != summaries.directDps);
        expectBounds(second->summaries.directDps, *second->directDps);
    }

    void aSpanChangeReusesBothEstimates() {
        const Swing swing;
        FusionComputation computation;
        const FusionResultPtr whole = computation.run(swing.request(1e4), 1, {});
        FusionRequest zoomed = swing.request(1e4);
        zoomed.statisticsSpan = SampleSpan{1000, 2000};
        const FusionResultPtr part = computation.run(zoomed, 2, {});
        QVERIFY(part->directDps == whole->directDps);
        QVERIFY(part->differencingDps == whole->differencingDps);
        QVERIFY(part->directErrorDps == whole->directErrorDps);
        QCOMPARE(rowLabelled(part->report, "direct").error->sampleCount, std::size_t{2000});
        // A new data revision runs both again.
        FusionRequest changed = swing.request(1e4);
        changed.dataRevision = 2;
        QVERIFY(computation.run(changed, 3, {})->differencingDps != whole->differencingDps);
    }

    void badRequestsFailWithAReason() {
        const Swing swing;
        FusionComputation computation;
        FusionRequest request = swing.request(-1.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computation.run(request, 1, {}));
        request = swing.request(1e4);
        request.array = std::make_shared<const GyroArrayModel>(
            GyroArrayModel::identical(3, swing.array->fsHz(), 6.2, 100.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computation.run(request, 2, {}));
    }

    void aRunSupersededFromAnotherThreadLeavesTheComputationUsable() {
        // Long enough for a flag set from another thread to land while both models run (the
        // differencing one on a thread of its own).
        const FusionRequest request = vgyro::ui::testing::longStaticRequest();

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
        QVERIFY_THROWS_EXCEPTION(FusionSuperseded, computation.run(request, 1, superseded));
        gui.join();

        // The same computation carries on as a fresh one would.
        const FusionResultPtr again = computation.run(request, 2, {});
        const FusionResultPtr fresh = FusionComputation().run(request, 3, {});
        QVERIFY(*again->directDps == *fresh->directDps);
        QVERIFY(*again->differencingDps == *fresh->differencingDps);
        QCOMPARE(rowLabelled(again->report, "direct").meanDps,
                 rowLabelled(fresh->report, "direct").meanDps);
    }
};

QTEST_GUILESS_MAIN(FusionComputationTest)
#include "fusion_computation_test.moc"
