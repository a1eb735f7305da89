// The Bode plot's two stacked plots: magnitude above, phase below, one frequency axis for
// both (zoom, step back, reset), and axis labels that fit their scales at any q_omega.
#include "core/analysis/frequency_response.hpp"
#include "core/model/gyro_array.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/plot_style.hpp"

#include <QtTest>
#include <qwt_interval.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>

using vgyro::ui::BodeCurveSpec;
using vgyro::ui::BodePlot;

namespace {

// The direct model's responses at q and a decade either side, as the GUI shows them, with
// the differencing model's, over 1e-4 .. 100 Hz (a 200 Hz array).
std::vector<BodeCurveSpec> responsesAt(double qOmegaDegH) {
    const vgyro::GyroArrayModel array = vgyro::GyroArrayModel::identical(6, 200.0, 6.0, 100.0);
    const std::vector<double> f = vgyro::logSpacedFrequencies(1e-4, 100.0, 20);
    std::vector<BodeCurveSpec> specs;
    for (const double q : {qOmegaDegH / 10.0, qOmegaDegH, qOmegaDegH * 10.0}) {
        const vgyro::BodeCurve c = vgyro::bode(vgyro::ContinuousDirectResponse(array, q), f);
        specs.push_back({QStringLiteral("direct q=%1").arg(q), c.frequencyHz, c.magnitudeDb,
                         c.phaseDeg, vgyro::ui::PlotStyle::roleColor(vgyro::ui::SeriesRole::Direct),
                         q == qOmegaDegH});
    }
    const vgyro::BodeCurve d = vgyro::bode(vgyro::discreteDifferencingResponse(array), f);
    specs.push_back({QStringLiteral("differencing"), d.frequencyHz, d.magnitudeDb, d.phaseDeg,
                     vgyro::ui::PlotStyle::roleColor(vgyro::ui::SeriesRole::Differencing), true});
    return specs;
}

QwtInterval shown(const QwtPlot& plot, QwtAxisId axis) {
    const QwtScaleDiv& div = plot.axisScaleDiv(axis);
    return {div.lowerBound(), div.upperBound()};
}

void dragZoom(QwtPlot& plot, double x0, double x1) {
    QWidget* canvas = plot.canvas();
    const QPoint from(static_cast<int>(x0 * canvas->width()), canvas->height() / 5);
    const QPoint to(static_cast<int>(x1 * canvas->width()), 4 * canvas->height() / 5);
    QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(canvas, (from + to) / 2);
    QTest::mouseMove(canvas, to);
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
}

void rightClick(QwtPlot& plot) {
    QWidget* canvas = plot.canvas();
    const QPoint middle(canvas->width() / 2, canvas->height() / 2);
    QTest::mousePress(canvas, Qt::RightButton, Qt::NoModifier, middle);
    QTest::mouseRelease(canvas, Qt::RightButton, Qt::NoModifier, middle);
}

// Every major tick label of a visible axis lies inside its scale widget (a child widget
// paints nothing outside its rectangle: a label beyond it is cut).
QStringList clippedLabels(const QwtPlot& plot) {
    QStringList clipped;
    for (const QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft}) {
        const QwtScaleWidget* scale = plot.axisWidget(axis);
        const QwtScaleDraw* draw = scale->scaleDraw();
        for (const double value : plot.axisScaleDiv(axis).ticks(QwtScaleDiv::MajorTick)) {
            const QRect label = draw->boundingLabelRect(scale->font(), value);
            if (!label.isEmpty() && !scale->rect().contains(label)) {
                clipped << QStringLiteral("%1 label %2 at %3,%4 %5x%6 in %7x%8")
                               .arg(axis == QwtAxis::XBottom ? "x" : "y")
                               .arg(draw->label(value).text())
                               .arg(label.x())
                               .arg(label.y())
                               .arg(label.width())
                               .arg(label.height())
                               .arg(scale->width())
                               .arg(scale->height());
            }
        }
    }
    return clipped;
}

} // namespace

class BodePlotTest : public QObject {
    Q_OBJECT

private slots:
    void magnitudeAbovePhaseBelow() {
        BodePlot plot;
        plot.resize(900, 700);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setResponses(responsesAt(1e4));
        plot.setBandwidthMarkers({{QStringLiteral("-3 dB: 10 Hz"), 10.0, QColor(Qt::red)}});
        QVERIFY(plot.magnitudePlot()->geometry().bottom() <= plot.phasePlot()->geometry().top());
        // Two canvases of one width over the same frequencies, one above the other.
        QCOMPARE(plot.magnitudePlot()->canvas()->width(), plot.phasePlot()->canvas()->width());
        QCOMPARE(plot.magnitudePlot()->canvas()->mapTo(&plot, QPoint()).x(),
                 plot.phasePlot()->canvas()->mapTo(&plot, QPoint()).x());
        QCOMPARE(shown(*plot.magnitudePlot(), QwtAxis::XBottom),
                 shown(*plot.phasePlot(), QwtAxis::XBottom));
        // The -3 dB guide and the labelled bandwidth marker are on the magnitude plot.
        QCOMPARE(plot.bandwidthMarkers().size(), std::size_t{1});
        QCOMPARE(plot.bandwidthMarkers()[0]->plot(), plot.magnitudePlot());
        bool guide = false;
        for (const QwtPlotItem* item :
             plot.magnitudePlot()->itemList(QwtPlotItem::Rtti_PlotMarker)) {
            const auto* marker = static_cast<const QwtPlotMarker*>(item);
            guide =
                guide || (marker->lineStyle() == QwtPlotMarker::HLine && marker->yValue() == -3.0);
        }
        QVERIFY(guide);
        // Each y axis has its own zero: the phase plot shows the phase's range.
        double lowestPhase = 0.0;
        for (const BodeCurveSpec& spec : responsesAt(1e4)) {
            lowestPhase = std::min(lowestPhase,
                                   *std::min_element(spec.phaseDeg.begin(), spec.phaseDeg.end()));
        }
        const QwtInterval phaseAxis = shown(*plot.phasePlot(), QwtAxis::YLeft);
        QVERIFY(phaseAxis.minValue() <= lowestPhase && phaseAxis.maxValue() >= 0.0);
    }

    void theFrequencyAxisIsShared() {
        BodePlot plot;
        plot.resize(900, 700);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setResponses(responsesAt(1e4));
        const QwtInterval whole = shown(*plot.magnitudePlot(), QwtAxis::XBottom);
        dragZoom(*plot.phasePlot(), 0.5, 0.9);
        const QwtInterval first = shown(*plot.phasePlot(), QwtAxis::XBottom);
        QVERIFY(first.minValue() > whole.minValue() && first.maxValue() < whole.maxValue());
        QCOMPARE(shown(*plot.magnitudePlot(), QwtAxis::XBottom), first);
        dragZoom(*plot.magnitudePlot(), 0.2, 0.6);
        const QwtInterval second = shown(*plot.magnitudePlot(), QwtAxis::XBottom);
        QVERIFY(second.minValue() > first.minValue() && second.maxValue() < first.maxValue());
        QCOMPARE(shown(*plot.phasePlot(), QwtAxis::XBottom), second);
        QVERIFY(plot.isZoomed());
        // One step back on either plot moves both.
        rightClick(*plot.phasePlot());
        QCOMPARE(shown(*plot.phasePlot(), QwtAxis::XBottom), first);
        QCOMPARE(shown(*plot.magnitudePlot(), QwtAxis::XBottom), first);
        plot.resetZoom();
        QCOMPARE(shown(*plot.magnitudePlot(), QwtAxis::XBottom), whole);
        QCOMPARE(shown(*plot.phasePlot(), QwtAxis::XBottom), whole);
        QVERIFY(!plot.isZoomed());
    }

    void axisLabelsFitAtAnyQOmega_data() {
        QTest::addColumn<double>("qOmegaDegH");
        QTest::newRow("q 1") << 1.0;
        QTest::newRow("q 1e4") << 1e4;
        QTest::newRow("q 1e10") << 1e10;
    }
    void axisLabelsFitAtAnyQOmega() {
        QFETCH(double, qOmegaDegH);
        BodePlot plot;
        plot.setTitle(QStringLiteral("Frequency response"));
        plot.resize(900, 600);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setResponses(responsesAt(qOmegaDegH));
        QCoreApplication::processEvents(); // the aligner's pass
        for (const QwtPlot* p : {static_cast<const QwtPlot*>(plot.magnitudePlot()),
                                 static_cast<const QwtPlot*>(plot.phasePlot())}) {
            const QStringList clipped = clippedLabels(*p);
            QVERIFY2(clipped.isEmpty(), qPrintable(clipped.join(QStringLiteral("; "))));
            QVERIFY(p->axisScaleDiv(QwtAxis::YLeft).ticks(QwtScaleDiv::MajorTick).size() >= 2);
        }
    }
};

QTEST_MAIN(BodePlotTest)
#include "bode_plot_test.moc"
