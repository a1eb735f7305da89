// Zooming linked time plots as a user does: rubber-band zooms and right clicks on one plot
// with a re-filter (new data) after each zoom, as the GUI does, and the y axes of the plots
// that follow the time range.
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/plots/time_plot.hpp"

#include <QtTest>
#include <cmath>
#include <qwt_interval.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>

using vgyro::SeriesView;
using vgyro::ui::TimeAxisGroup;
using vgyro::ui::TimeCurve;
using vgyro::ui::TimePlot;

namespace {

constexpr double kDurationS = 100.0;

// y = offset + slope * t over 0..100 s at fsHz.
SeriesView line(double slope, double offset, double fsHz) {
    const auto n = static_cast<std::size_t>(kDurationS * fsHz) + 1;
    std::vector<double> t(n);
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k) {
        t[k] = static_cast<double>(k) / fsHz;
        y[k] = offset + slope * t[k];
    }
    return SeriesView::owning(std::move(t), std::move(y));
}

std::vector<TimeCurve> curves(double slope, double offset, double fsHz) {
    return {{QStringLiteral("line"), line(slope, offset, fsHz),
             vgyro::ui::PlotStyle::channelColor(0), 1.0, true, nullptr}};
}

QwtInterval shown(const TimePlot& plot, QwtAxisId axis) {
    const QwtScaleDiv& div = plot.axisScaleDiv(axis);
    return {std::min(div.lowerBound(), div.upperBound()),
            std::max(div.lowerBound(), div.upperBound())};
}

// A rubber band over the canvas fractions x0..x1 (of the width) and y0..y1 (of the height).
void dragZoom(TimePlot& plot, double x0, double x1, double y0, double y1) {
    QWidget* canvas = plot.canvas();
    const QPoint from(static_cast<int>(x0 * canvas->width()),
                      static_cast<int>(y0 * canvas->height()));
    const QPoint to(static_cast<int>(x1 * canvas->width()),
                    static_cast<int>(y1 * canvas->height()));
    QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(canvas, (from + to) / 2);
    QTest::mouseMove(canvas, to);
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
}

void rightClick(TimePlot& plot) {
    QWidget* canvas = plot.canvas();
    const QPoint middle(canvas->width() / 2, canvas->height() / 2);
    QTest::mousePress(canvas, Qt::RightButton, Qt::NoModifier, middle);
    QTest::mouseRelease(canvas, Qt::RightButton, Qt::NoModifier, middle);
}

// Three linked plots (the time view's raw, fused and error plots) of y = a t + b lines.
struct LinkedPlots {
    explicit LinkedPlots(double fsHz = 10.0)
        : fsHz_(fsHz) {
        for (TimePlot* plot : {&raw, &fused, &errors}) {
            plot->resize(800, 300);
            plot->show();
            exposed = QTest::qWaitForWindowExposed(plot) && exposed;
            group.addPlot(plot);
        }
        refilter();
    }
    // What a re-filter after a zoom does: the same curves over new data.
    void refilter() {
        raw.setCurves(curves(1.0, 0.0, fsHz_));
        fused.setCurves(curves(-2.0, 50.0, fsHz_));
        errors.setCurves(curves(0.01, -0.5, fsHz_));
    }
    TimePlot raw{QStringLiteral("rate"), QStringLiteral("deg/s")};
    TimePlot fused{QStringLiteral("rate"), QStringLiteral("deg/s")};
    TimePlot errors{QStringLiteral("error"), QStringLiteral("deg/s")};
    TimeAxisGroup group;
    bool exposed = true;
    double fsHz_;
};

} // namespace

class ZoomTest : public QObject {
    Q_OBJECT

private slots:
    void rightClickStepsBackOneZoom() {
        LinkedPlots plots;
        QVERIFY(plots.exposed);
        QCOMPARE(shown(plots.fused, QwtAxis::XBottom), QwtInterval(0.0, kDurationS));
        std::vector<QwtInterval> steps;
        for (int i = 0; i < 3; ++i) {
            dragZoom(plots.fused, 0.2, 0.7, 0.2, 0.8);
            plots.refilter();
            steps.push_back(shown(plots.fused, QwtAxis::XBottom));
            QVERIFY(steps.back().width() < (i == 0 ? kDurationS : steps[steps.size() - 2].width()));
        }
        rightClick(plots.fused);
        QCOMPARE(shown(plots.fused, QwtAxis::XBottom), steps[1]);
        QCOMPARE(shown(plots.raw, QwtAxis::XBottom), steps[1]); // the others follow
        plots.refilter();
        // A linked plot steps back along the same steps.
        rightClick(plots.raw);
        QCOMPARE(shown(plots.raw, QwtAxis::XBottom), steps[0]);
        QCOMPARE(shown(plots.fused, QwtAxis::XBottom), steps[0]);
        plots.refilter();
        dragZoom(plots.errors, 0.3, 0.6, 0.2, 0.8);
        plots.refilter();
        rightClick(plots.fused);
        QCOMPARE(shown(plots.fused, QwtAxis::XBottom), steps[0]);
        rightClick(plots.fused);
        QCOMPARE(shown(plots.fused, QwtAxis::XBottom), QwtInterval(0.0, kDurationS));
        QVERIFY(!plots.fused.isZoomed());
    }

    // The plots that follow the zoomed one show their curves over the visible time, not
    // flattened into the y range of the whole record.
    void linkedPlotsFitTheirYToTheVisibleTime_data() {
        QTest::addColumn<double>("fsHz");
        QTest::newRow("1001 samples, scanned") << 10.0;
        QTest::newRow("100001 samples, from the envelope") << 1000.0;
    }
    void linkedPlotsFitTheirYToTheVisibleTime() {
        QFETCH(double, fsHz);
        LinkedPlots plots(fsHz);
        QVERIFY(plots.exposed);
        dragZoom(plots.fused, 0.1, 0.2, 0.3, 0.6);
        plots.refilter();
        const QwtInterval t = shown(plots.fused, QwtAxis::XBottom);
        QVERIFY(t.width() < 0.2 * kDurationS);
        struct Line {
            const TimePlot* plot;
            double slope;
            double offset;
        };
        for (const Line& l : {Line{&plots.raw, 1.0, 0.0}, Line{&plots.errors, 0.01, -0.5}}) {
            const double a = l.offset + l.slope * t.minValue();
            const double b = l.offset + l.slope * t.maxValue();
            const QwtInterval visible(std::min(a, b), std::max(a, b));
            const QwtInterval y = shown(*l.plot, QwtAxis::YLeft);
            QVERIFY2(y.minValue() <= visible.minValue() && y.maxValue() >= visible.maxValue(),
                     qPrintable(QStringLiteral("y %1..%2 misses %3..%4")
                                    .arg(y.minValue())
                                    .arg(y.maxValue())
                                    .arg(visible.minValue())
                                    .arg(visible.maxValue())));
            // The curve fills a good part of the height (the whole record's range would
            // leave it at a tenth).
            QVERIFY2(visible.width() > 0.4 * y.width(),
                     qPrintable(QStringLiteral("y %1..%2 for %3..%4")
                                    .arg(y.minValue())
                                    .arg(y.maxValue())
                                    .arg(visible.minValue())
                                    .arg(visible.maxValue())));
        }
        // A step back to the whole record gives the whole y range again.
        rightClick(plots.fused);
        QCOMPARE(shown(plots.raw, QwtAxis::XBottom), QwtInterval(0.0, kDurationS));
        QVERIFY(shown(plots.raw, QwtAxis::YLeft).maxValue() >= kDurationS);
    }
};

QTEST_MAIN(ZoomTest)
#include "zoom_test.moc"
