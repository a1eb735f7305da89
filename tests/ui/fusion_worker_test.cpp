// The fusion worker: both models off the GUI thread, only the newest request's result
// delivered, recent results answered without a worker run (and never over a newer request),
// failures as text and a clean shutdown mid-run.

#include "tests/core/fusion_fixture.hpp"
#include "ui/fusion/fusion_worker.hpp"

#include <QSignalSpy>
#include <QtTest>
#include <memory>

using namespace vgyro;
using namespace vgyro::ui;
using vgyro::test::Swing;

class FusionWorkerTest : public QObject {
    Q_OBJECT

private slots:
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

    void aRecentQOmegaIsAnsweredWithoutAWorkerRun() {
        const Swing swing;
        FusionController controller;
        QSignalSpy results(&controller, &FusionController::resultReady);
        for (const double q : {1e4, 1e3}) {
            controller.submit(swing.request(q));
            QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 60000);
        }
        QCOMPARE(controller.workerRunCount(), 2U);
        const auto first = results.at(0).at(0).value<FusionResultPtr>();

        const std::uint64_t generation = controller.submit(swing.request(1e4));
        QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 10000);
        QCOMPARE(controller.workerRunCount(), 2U); // no filter ran for the step back
        QCOMPARE(results.count(), 3);
        const auto back = results.at(2).at(0).value<FusionResultPtr>();
        QVERIFY(back->fromCache);
        QCOMPARE(back->generation, generation);
        QCOMPARE(back->request.qOmega, 1e4);
        QVERIFY(back->directDps == first->directDps); // the very series shown the first time
    }

    void aCachedAnswerNeverReplacesANewerRequest() {
        const Swing swing;
        FusionController controller;
        QSignalSpy results(&controller, &FusionController::resultReady);
        controller.submit(swing.request(1e4));
        QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 60000);
        // The cached answer is queued; the newer request comes before it is delivered.
        controller.submit(swing.request(1e4));
        controller.submit(swing.request(1e2));
        QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 60000);
        QTest::qWait(50); // a stale answer would arrive now
        QCOMPARE(results.count(), 2);
        QCOMPARE(results.at(1).at(0).value<FusionResultPtr>()->request.qOmega, 1e2);
        QVERIFY(!results.at(1).at(0).value<FusionResultPtr>()->fromCache);

        // And the other way round: a cached answer after a running request supersedes it.
        controller.submit(swing.request(1e6));
        controller.submit(swing.request(1e2));
        QTRY_VERIFY_WITH_TIMEOUT(!controller.isBusy(), 60000);
        QTest::qWait(50);
        QCOMPARE(results.count(), 3);
        QCOMPARE(results.at(2).at(0).value<FusionResultPtr>()->request.qOmega, 1e2);
        QVERIFY(results.at(2).at(0).value<FusionResultPtr>()->fromCache);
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
        // The run is still going when the controller goes. That a supersede stops a run
        // between two blocks is the core's test; here the worker is handed back cleanly.
        const FusionRequest request = vgyro::test::longStaticRequest();
        FusionController controller;
        controller.submit(request);
        QTest::qWait(20);
        QVERIFY(controller.isBusy());
    }
};

QTEST_GUILESS_MAIN(FusionWorkerTest)
#include "fusion_worker_test.moc"
