// The Tuning tab driven offscreen: its best q_omega is core tuneQOmega's for the same data
// (run here on its own), a click on the curve and "Use best q_omega" set the filter panel's
// q_omega and re-run the filters, the log-likelihood replaces the error without a reference,
// the best q_omega goes into the statistics notes, and a newer request or closing cancels a
// running tuning.

#include "core/analysis/q_omega_tuning.hpp"
#include "core/sim/scenarios.hpp"
#include "tests/core/fusion_fixture.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/tuning_plot.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"
#include "ui/views/tuning_view.hpp"

#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

using namespace vgyro;
using namespace vgyro::ui;

namespace {

const QString kSwingFile = QStringLiteral(VGYRO_SAMPLE_DATA_DIR "/table5-turntable-swing.csv");
constexpr int kTimeoutMs = 60000;

void waitForPicture(MainWindow& window) {
    QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
}

// Shows the Tuning tab of a window with a result and waits for its tuning.
const QOmegaTuning& tuningOf(MainWindow& window) {
    QSignalSpy computed(window.tuningView(), &TuningView::computed);
    window.showTab(QStringLiteral("tuning"));
    if (window.tuningView()->isComputing() || computed.isEmpty()) {
        computed.wait(kTimeoutMs);
    }
    [&] {
        QVERIFY2(window.tuningView()->tuning().has_value(),
                 qPrintable(window.tuningView()->statusText()));
    }();
    return *window.tuningView()->tuning();
}

// core tuneQOmega on the window's data, with the tab's range and grid.
QOmegaTuning coreTuning(const MainWindow& window, TuningCriterion criterion) {
    const FusionRequest& request = window.lastResult()->request;
    QOmegaTuningSpec spec(*request.array, request.options);
    spec.criterion = criterion;
    spec.span = request.statisticsSpan;
    spec.minQOmegaDegH = 1.0;
    spec.maxQOmegaDegH = 1e10;
    return tuneQOmega(*request.recording, window.lastResult()->resolvedReference, spec);
}

QString shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", value);
    return QString::fromLatin1(text);
}

bool hasComment(const MainWindow& window, const QString& text) {
    for (const std::string& line : window.statisticsModel()->table()->comments()) {
        if (QString::fromStdString(line) == text) {
            return true;
        }
    }
    return false;
}

FusionResultPtr resultOf(const FusionRequest& request, ReferenceSignal reference) {
    auto result = std::make_shared<FusionResult>();
    result->request = request;
    result->resolvedReference = reference;
    return result;
}

} // namespace

class TuningViewTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theBestQOmegaIsTheCoresAndANote() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const QOmegaTuning& shown = tuningOf(window);
        const QOmegaTuning core = coreTuning(window, TuningCriterion::ErrorStd);
        QCOMPARE(shown.criterion, TuningCriterion::ErrorStd);
        QCOMPARE(shown.best.qOmegaDegH, core.best.qOmegaDegH);
        QCOMPARE(shown.best.value, core.best.value);
        QCOMPARE(shown.grid.size(), std::size_t{41});
        // The swing has an interior optimum, below the differencing model's error.
        QVERIFY(!core.bestAtRangeEnd);
        QVERIFY(core.best.value < *core.differencingValue);
        const TuningPlot* plot = window.tuningView()->plot();
        QCOMPARE(plot->bestMarker()->xValue(), core.best.qOmegaDegH);
        QCOMPARE(plot->directCurve()->dataSize(), core.grid.size() + core.refinement.size());
        QVERIFY(plot->flatCurve() != nullptr);
        QCOMPARE(plot->flatCurve()->sample(0).y(), *core.differencingValue);
        const QString note =
            QStringLiteral("note: best q_omega by 1-sigma error: %1 deg/h (%2 deg/s)")
                .arg(shortNumber(core.best.qOmegaDegH), shortNumber(core.best.value));
        QVERIFY2(hasComment(window, note), qPrintable(note));

        // The RMS criterion is core's too.
        QSignalSpy computed(window.tuningView(), &TuningView::computed);
        window.tuningView()->setErrorCriterion(TuningCriterion::ErrorRms);
        QVERIFY(computed.wait(kTimeoutMs));
        QCOMPARE(window.tuningView()->tuning()->best.qOmegaDegH,
                 coreTuning(window, TuningCriterion::ErrorRms).best.qOmegaDegH);
    }

    void theTuningFollowsTheZoomedSpan() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        tuningOf(window);
        QSignalSpy computed(window.tuningView(), &TuningView::computed);
        emit window.timeView()->timeRangeChanged(10.0, 30.0); // as a zoom of the time plots
        QVERIFY(computed.wait(kTimeoutMs));
        const SampleSpan span = sampleSpanForTime(window.source()->recording->timeS, 10.0, 30.0);
        QCOMPARE(window.lastResult()->request.statisticsSpan, std::optional(span));
        const QOmegaTuning& shown = *window.tuningView()->tuning();
        QCOMPARE(shown.span, span);
        QCOMPARE(shown.best.qOmegaDegH,
                 coreTuning(window, TuningCriterion::ErrorStd).best.qOmegaDegH);
        // The table's note is the new span's, and only that one.
        int notes = 0;
        for (const std::string& line : window.statisticsModel()->table()->comments()) {
            notes += QString::fromStdString(line).startsWith(QStringLiteral("note: best q_omega"));
        }
        QCOMPARE(notes, 1);
        QVERIFY(hasComment(
            window, QStringLiteral("note: best q_omega by 1-sigma error: %1 deg/h "
                                   "(%2 deg/s)")
                        .arg(shortNumber(shown.best.qOmegaDegH), shortNumber(shown.best.value))));
    }

    void aClickOnTheCurveSetsQOmega() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        tuningOf(window);
        TuningPlot* plot = window.tuningView()->plot();
        const double wanted = 1e6;
        const int x = plot->pixelOfQOmega(wanted);
        QTest::mouseClick(plot->canvas(), Qt::LeftButton, {},
                          QPoint(x, plot->canvas()->height() / 2));
        // Within a pixel of the log axis.
        const QwtScaleMap map = plot->canvasMap(QwtAxis::XBottom);
        const double decadesPerPixel = std::log10(map.invTransform(x + 1) / map.invTransform(x));
        const double q = window.filterPanel()->qOmega();
        QVERIFY2(std::abs(std::log10(q / wanted)) <= decadesPerPixel,
                 qPrintable(QString::number(q)));
        // The filters ran again for it, and the marker follows.
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult()->request.qOmega == q && !window.isBusy(),
                                 kTimeoutMs);
        QCOMPARE(plot->currentMarker()->xValue(), q);
    }

    void useBestSetsQOmega() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const double best = tuningOf(window).best.qOmegaDegH;
        QPushButton* useBest = nullptr;
        for (QPushButton* button : window.tuningView()->findChildren<QPushButton*>()) {
            if (button->text() == QStringLiteral("Use best q_omega")) {
                useBest = button;
            }
        }
        QVERIFY(useBest != nullptr && useBest->isEnabled());
        useBest->click();
        // The spin box keeps two decimals.
        QVERIFY(std::abs(window.filterPanel()->qOmega() - best) <= 0.005);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult()->request.qOmega ==
                                         window.filterPanel()->qOmega() &&
                                     !window.isBusy(),
                                 kTimeoutMs);
    }

    void withoutAReferenceTheLikelihoodShows() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        window.referencePanel()->setMode(ReferencePanel::Mode::None);
        QTRY_VERIFY_WITH_TIMEOUT(std::holds_alternative<ReferenceSignal::None>(
                                     window.lastResult()->resolvedReference.kind) &&
                                     !window.isBusy(),
                                 kTimeoutMs);
        const QOmegaTuning& shown = tuningOf(window);
        QCOMPARE(shown.criterion, TuningCriterion::LogLikelihood);
        const QOmegaTuning core = coreTuning(window, TuningCriterion::LogLikelihood);
        QCOMPARE(shown.best.qOmegaDegH, core.best.qOmegaDegH);
        const TuningPlot* plot = window.tuningView()->plot();
        QCOMPARE(plot->axisTitle(QwtAxis::YLeft).text(), QStringLiteral("log-likelihood [-]"));
        QVERIFY(plot->flatCurve() == nullptr); // the differencing model has no likelihood here
        // The maximum: no evaluated point lies above it.
        for (const TuningPoint& point : core.grid) {
            QVERIFY(point.value <= shown.best.value);
        }
        QVERIFY(hasComment(
            window, QStringLiteral("note: best q_omega by likelihood: %1 deg/h "
                                   "(log-likelihood %2)")
                        .arg(shortNumber(core.best.qOmegaDegH), shortNumber(core.best.value))));
    }

    void thePlotRefusesCurvesItCannotShow() {
        TuningPlot plot;
        TuningCurveSpec lengths;
        lengths.qOmegaDegH = {1.0, 10.0};
        lengths.values = {0.5};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, plot.setCurve(lengths));
        TuningCurveSpec zeroQ;
        zeroQ.qOmegaDegH = {0.0, 10.0};
        zeroQ.values = {0.5, 0.4};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, plot.setCurve(zeroQ));
        TuningCurveSpec zeroError; // a log y axis cannot show an error of 0
        zeroError.logValues = true;
        zeroError.qOmegaDegH = {1.0, 10.0};
        zeroError.values = {0.0, 0.4};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, plot.setCurve(zeroError));
        zeroError.logValues = false; // a log-likelihood of 0 is fine on a linear axis
        plot.setCurve(zeroError);
        QVERIFY(plot.hasCurve());
    }

    void aNewerRequestCancelsARunningOne() {
        const FusionRequest hour = vgyro::test::longStaticRequest();
        const vgyro::test::Swing swing;
        TuningView view;
        QSignalSpy computed(&view, &TuningView::computed);
        QSignalSpy superseded(&view, &TuningView::superseded);
        view.follow(resultOf(hour, ReferenceSignal::constant(0.0)));
        QTest::qWait(100); // the hour's tuning is under way
        view.follow(resultOf(swing.request(1e4), ReferenceSignal::recordingColumn()));
        QVERIFY(computed.wait(kTimeoutMs));
        QCOMPARE(superseded.count(), 1);
        QCOMPARE(computed.count(), 1);
        QCOMPARE(view.tuning()->span.count, swing.recording->sampleCount());
    }

    void closingCancelsARunningTuning() {
        // How soon a cancel stops a filter run is the core's test (within one block); here
        // closing the view mid-run hands the worker back cleanly (no hang, leak or race).
        const FusionRequest hour = vgyro::test::longStaticRequest();
        {
            TuningView view;
            view.follow(resultOf(hour, ReferenceSignal::constant(0.0)));
            // The progress shows in the status line ("tuning q_omega: 3 of 52 filter runs").
            QTRY_VERIFY_WITH_TIMEOUT(view.statusText().contains(QStringLiteral(" filter runs")),
                                     kTimeoutMs);
            QVERIFY(view.isComputing());
        }
    }
};

QTEST_MAIN(TuningViewTest)
#include "tuning_view_test.moc"
