// The fusion worker: both models off the GUI thread, only the newest request's result
// delivered, failures as text and a clean shutdown mid-run.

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
