// The fusion worker: both models off the GUI thread, results against the core's own
// report, what a q_omega move re-runs, superseded requests and a clean shutdown mid-run.

#include "analysis/fusion_report.hpp"
#include "sim/scenarios.hpp"
#include "ui/fusion/fusion_worker.hpp"

#include <QSignalSpy>
#include <QtTest>
#include <memory>

using namespace vgyro;
using namespace vgyro::ui;

namespace {

struct Swing {
    Scenario scenario = vgyro::scenario("table5-turntable-swing", 7);
    std::shared_ptr<const Recording> recording =
        std::make_shared<const Recording>(simulateArray(scenario.spec));
    std::shared_ptr<const GyroArrayModel> array =
        std::make_shared<const GyroArrayModel>(scenario.spec.array);

    FusionRequest request(double qOmega) const {
        FusionRequest r;
        r.recording = recording;
        r.array = array;
        r.reference.kind = ReferenceSignal::recordingColumn();
        r.qOmega = qOmega;
        r.dataRevision = 1;
        return r;
    }
};

const EstimateRow& rowLabelled(const FusionReport& report, const std::string& label) {
    for (const EstimateRow& row : report.rows) {
        if (row.label == label) {
            return row;
        }
    }
    throw std::runtime_error("no row " + label);
}

} // namespace

class FusionWorkerTest : public QObject {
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

    void onlyTheNewestRequestIsDelivered() {
        const Swing swing;
        FusionController controller;
        QSignalSpy results(&controller, &FusionController::resultReady);
        const std::vector<double> qs = {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6};
        for (const double q : qs) {
            controller.submit(swing.request(q));
        }
        QVERIFY(controller.isBusy());
        QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 60000);
        QTest::qWait(50); // a stale result would arrive now
        QCOMPARE(results.count(), 1);
        const auto result = results.takeFirst().at(0).value<FusionResultPtr>();
        QCOMPARE(result->request.qOmega, qs.back());
    }

    void failuresAreReportedAsText() {
        const Swing swing;
        FusionController controller;
        QSignalSpy failures(&controller, &FusionController::runFailed);
        controller.submit(swing.request(0.0));
        QTRY_COMPARE_WITH_TIMEOUT(failures.count(), 1, 10000);
        QVERIFY(failures.takeFirst().at(0).toString().contains("q_omega"));
    }

    void destroyingTheControllerMidRunReturns() {
        // An hour of six gyros: the run is still going when the controller goes.
        Scenario hour = vgyro::scenario("static", 3);
        hour.spec.durationS = 3600.0;
        FusionRequest request;
        request.recording = std::make_shared<const Recording>(simulateArray(hour.spec));
        request.array = std::make_shared<const GyroArrayModel>(hour.spec.array);
        request.options.steadyStateFastPath = false;
        request.dataRevision = 1;
        QElapsedTimer clock;
        {
            FusionController controller;
            controller.submit(request);
            QTest::qWait(20);
            clock.start();
        }
        // Superseded between two blocks: well under the full run.
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
    }
};

QTEST_GUILESS_MAIN(FusionWorkerTest)
#include "fusion_worker_test.moc"
