// The plot widgets of ui/plots: the series adapter, the time plots and their linked axes, the
// cursor readouts, per-pixel decimation, the kept images of unchanged curves and the replots
// skipped for unchanged data, the Bode and Allan plots; headless (offscreen).

#include "core/analysis/frequency_response.hpp"
#include "core/model/gyro_array.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/plots/allan_plot.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/canvas_aligner.hpp"
#include "ui/plots/curve_layer.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/polyline_stroke.hpp"
#include "ui/plots/series_data.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/plots/time_plot.hpp"

#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPicture>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>
#include <limits>
#include <memory>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_plot_zoomer.h>
#include <qwt_point_mapper.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <vector>

Q_DECLARE_METATYPE(vgyro::ui::NoiseTerm)
Q_DECLARE_METATYPE(vgyro::TauBounds)

using vgyro::SeriesView;
using vgyro::ui::TimeCurve;
using vgyro::ui::TimePlot;

namespace {

// y = slope * t at fsHz over durationS, as a view that owns its data.
SeriesView ramp(double slope, double fsHz, double durationS) {
    const auto n = static_cast<std::size_t>(std::lround(durationS * fsHz)) + 1;
    std::vector<double> t(n);
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k) {
        t[k] = static_cast<double>(k) / fsHz;
        y[k] = slope * t[k];
    }
    return SeriesView::owning(std::move(t), std::move(y));
}

TimeCurve curveOf(const QString& title, SeriesView series, bool visible = true) {
    return {title, std::move(series), vgyro::ui::PlotStyle::channelColor(0), 1.0, visible, nullptr};
}

bool legendChecked(const vgyro::ui::InteractivePlot& plot, const QwtPlotItem* item) {
    const auto* legend = qobject_cast<const QwtLegend*>(plot.legend());
    const auto* label = qobject_cast<const QwtLegendLabel*>(
        legend->legendWidget(plot.itemToInfo(const_cast<QwtPlotItem*>(item))));
    return label != nullptr && label->isChecked();
}

QwtLegendLabel* legendLabel(vgyro::ui::InteractivePlot& plot, const QwtPlotItem* item) {
    auto* legend = qobject_cast<QwtLegend*>(plot.legend());
    return qobject_cast<QwtLegendLabel*>(
        legend->legendWidget(plot.itemToInfo(const_cast<QwtPlotItem*>(item))));
}

// Lower and upper bound of an axis as shown.
std::pair<double, double> bounds(const QwtPlot& plot, QwtAxisId axis) {
    const QwtScaleDiv& div = plot.axisScaleDiv(axis);
    return {div.lowerBound(), div.upperBound()};
}

// Pixels of the image that are not (nearly) white.
int inkedPixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() < 200 || c.green() < 200 || c.blue() < 200) {
                ++count;
            }
        }
    }
    return count;
}

// A synthetic Allan curve: tau = 10^(i/10) s, i = 0..30, sigma = N/sqrt(tau) + K sqrt(tau/3)
// [deg/s], bounds +-10 %.
vgyro::AllanCurve syntheticAllan(double arwDps, double rrwDps) {
    vgyro::AllanCurve curve;
    for (int i = 0; i <= 30; ++i) {
        const double tau = std::pow(10.0, i / 10.0);
        const double sigma = arwDps / std::sqrt(tau) + rrwDps * std::sqrt(tau / 3.0);
        curve.tauS.push_back(tau);
        curve.adevDps.push_back(sigma);
        curve.lowerDps.push_back(0.9 * sigma);
        curve.upperDps.push_back(1.1 * sigma);
        curve.clusterSize.push_back(i + 1);
        curve.edf.push_back(100.0);
    }
    return curve;
}

vgyro::NoiseFit syntheticFit(const vgyro::AllanCurve& curve, double arwDps, double rrwDps) {
    vgyro::NoiseFit fit;
    fit.arw = vgyro::ArwFit{arwDps, arwDps * 60.0, {curve.tauS[0], curve.tauS[8], 9}};
    fit.rrw = vgyro::RrwFit{
        rrwDps, rrwDps * 3600.0 * 60.0, {curve.tauS[24], curve.tauS[30], 7}, std::nullopt};
    return fit;
}

// The first row of the image with a blue (0, 0, 255)-like pixel, or its height if none.
int topBlueRow(const QImage& image) {
    for (int row = 0; row < image.height(); ++row) {
        for (int col = 0; col < image.width(); ++col) {
            const QColor c = image.pixelColor(col, row);
            if (c.blue() > 200 && c.red() < 60 && c.green() < 60) {
                return row;
            }
        }
    }
    return image.height();
}

// Counts the paint events of the widgets it filters.
class PaintCounter : public QObject {
public:
    int count = 0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint) {
            ++count;
        }
        return QObject::eventFilter(watched, event);
    }
};

void showAndWait(QWidget& widget) {
    widget.resize(800, 450);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
}

} // namespace

class PlotsTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void seriesDataReadsWithStrideAndBoundsSkipNaN() {
        // A column-major 3 x 4 matrix: element (r, c) at r + 3 c; row 1 has stride 3.
        auto matrix = std::make_shared<std::vector<double>>(
            std::vector<double>{0.0, 10.0, 0.0, 0.0, -20.0, 0.0, 0.0,
                                std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 30.0, 0.0});
        auto time = std::make_shared<std::vector<double>>(std::vector<double>{0.0, 0.5, 1.0, 1.5});
        SeriesView view;
        view.keepAlive = matrix;
        view.x = time->data();
        view.y = matrix->data() + 1;
        view.count = 4;
        view.yStride = 3;
        vgyro::ui::SeriesData data(view);
        QCOMPARE(data.size(), size_t{4});
        QCOMPARE(data.sample(0), QPointF(0.0, 10.0));
        QCOMPARE(data.sample(1), QPointF(0.5, -20.0));
        QVERIFY(std::isnan(data.sample(2).y()));
        QCOMPARE(data.sample(3), QPointF(1.5, 30.0));
        // The NaN sample (t = 1.0) is left out; the others span t 0..1.5, y -20..30.
        QCOMPARE(data.boundingRect(), QRectF(QPointF(0.0, -20.0), QPointF(1.5, 30.0)));

        const double nan = std::numeric_limits<double>::quiet_NaN();
        const SeriesView allNan = SeriesView::owning({0.0, 1.0}, {nan, nan});
        QVERIFY(vgyro::ui::SeriesData(allNan).boundingRect().width() < 0.0);
        QVERIFY(vgyro::ui::SeriesData(SeriesView{}).boundingRect().width() < 0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SeriesView::owning({1.0, 2.0}, {1.0}));
    }

    void summaryHasBoundsAndPerBinExtremesInTimeOrder() {
        // Row 1 of a 2 x K matrix (stride 2): y = sin(k / 7) with a NaN, a spike of 50 and a
        // dip of -40; the expected figures are found here by a plain scan of the same values.
        constexpr qsizetype bin = vgyro::SeriesSummary::kEnvelopeBin;
        constexpr qsizetype count = 5 * bin + 17; // a last, partial bin
        auto values = std::make_shared<std::vector<double>>(2 * count, 99.0);
        auto time = std::make_shared<std::vector<double>>(count);
        for (qsizetype k = 0; k < count; ++k) {
            (*time)[static_cast<std::size_t>(k)] = 0.01 * static_cast<double>(k);
            (*values)[static_cast<std::size_t>(2 * k + 1)] = std::sin(static_cast<double>(k) / 7.0);
        }
        (*values)[2 * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
        (*values)[2 * (2 * bin + 5) + 1] = 50.0;
        (*values)[2 * (count - 2) + 1] = -40.0;
        const SeriesView view{values, time->data(), values->data() + 1, count, 2};
        const vgyro::SeriesSummaryPtr summary = vgyro::summarize(view);

        QCOMPARE(vgyro::ui::toRect(summary->bounds),
                 QRectF(QPointF(0.0, -40.0), QPointF(time->back(), 50.0)));
        QCOMPARE(static_cast<qsizetype>(summary->envelope.size()), 6);
        for (qsizetype b = 0; b < 6; ++b) {
            double low = std::numeric_limits<double>::infinity();
            double high = -low;
            for (qsizetype k = b * bin; k < std::min(count, (b + 1) * bin); ++k) {
                const double y = view.yAt(k);
                if (!std::isnan(y)) {
                    low = std::min(low, y);
                    high = std::max(high, y);
                }
            }
            const vgyro::EnvelopeBin& extremes = summary->envelope[static_cast<std::size_t>(b)];
            QVERIFY(extremes.earlier <= extremes.later); // in time order within the bin
            const double a = view.yAt(b * bin + extremes.earlier);
            const double c = view.yAt(b * bin + extremes.later);
            QCOMPARE(std::min(a, c), low);
            QCOMPARE(std::max(a, c), high);
        }
        // A given summary supplies the adapter's bounds; none leaves a series without any.
        QCOMPARE(vgyro::ui::SeriesData(view, summary).boundingRect(),
                 vgyro::ui::toRect(summary->bounds));
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const vgyro::SeriesSummaryPtr none =
            vgyro::summarize(SeriesView::owning({0.0, 1.0}, {nan, nan}));
        QVERIFY(none->bounds.empty);
        QVERIFY(vgyro::ui::toRect(none->bounds).width() < 0.0);
        QCOMPARE(none->envelope.size(), 1U); // one bin, without a finite sample
        QVERIFY(none->envelope.front().empty());
    }

    void nearestSampleIsFoundByBinarySearch() {
        const std::vector<double> x = {0.0, 1.0, 2.0, 4.0};
        using vgyro::nearestSampleIndex;
        QCOMPARE(nearestSampleIndex(x.data(), 4, -5.0), qsizetype{0});
        QCOMPARE(nearestSampleIndex(x.data(), 4, 1.4), qsizetype{1});
        QCOMPARE(nearestSampleIndex(x.data(), 4, 1.6), qsizetype{2});
        QCOMPARE(nearestSampleIndex(x.data(), 4, 3.1), qsizetype{3});
        QCOMPARE(nearestSampleIndex(x.data(), 4, 9.0), qsizetype{3});
        QCOMPARE(nearestSampleIndex(x.data(), 0, 1.0), qsizetype{-1});
    }

    void visibilityIsKeptAcrossSetCurves() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        plot.setCurves({curveOf("a", ramp(1, 10, 1)), curveOf("b", ramp(2, 10, 1)),
                        curveOf("c", ramp(3, 10, 1))});
        plot.setCurveVisible(QStringLiteral("b"), false);
        QCOMPARE(plot.visibleCurveTitles(), (QStringList{"a", "c"}));
        QVERIFY(!legendChecked(plot, plot.curve("b")));

        // A re-filter: b stays hidden, c stays shown, the new d takes its own flag.
        plot.setCurves({curveOf("b", ramp(2, 10, 1)), curveOf("c", ramp(3, 10, 1), false),
                        curveOf("d", ramp(4, 10, 1), false)});
        QCOMPARE(plot.curveTitles(), (QStringList{"b", "c", "d"}));
        QCOMPARE(plot.visibleCurveTitles(), (QStringList{"c"}));
        QVERIFY(!legendChecked(plot, plot.curve("b")));
        QVERIFY(legendChecked(plot, plot.curve("c")));
        QVERIFY(!plot.curve("b")->isVisible());
    }

    void legendClickTogglesCurve() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        plot.setCurves({curveOf("a", ramp(1, 10, 1)), curveOf("b", ramp(2, 10, 1))});
        QwtLegendLabel* label = legendLabel(plot, plot.curve("a"));
        QVERIFY(label != nullptr);
        QTest::mouseClick(label, Qt::LeftButton);
        QCOMPARE(plot.visibleCurveTitles(), (QStringList{"b"}));
        QTest::mouseClick(label, Qt::LeftButton);
        QCOMPARE(plot.visibleCurveTitles(), (QStringList{"a", "b"}));
    }

    void aHiddenLegendEntryIsGreyedAndStruckOut() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        plot.setCurves({curveOf("a", ramp(1, 10, 1)), curveOf("b", ramp(2, 10, 1))});
        QwtLegendLabel* a = legendLabel(plot, plot.curve("a"));
        QwtLegendLabel* b = legendLabel(plot, plot.curve("b"));
        QVERIFY(a != nullptr && b != nullptr);
        const auto textColor = [](const QwtLegendLabel* label) {
            return label->palette().color(QPalette::Text);
        };
        QVERIFY(!a->font().strikeOut());
        QTest::mouseClick(a, Qt::LeftButton);
        QVERIFY(a->font().strikeOut());
        QVERIFY(!b->font().strikeOut());
        // Greyed: the palette's disabled text colour, not the shown entries' one.
        QCOMPARE(textColor(a), plot.legend()->palette().color(QPalette::Disabled, QPalette::Text));
        QVERIFY(textColor(a) != textColor(b));
        QTest::mouseClick(a, Qt::LeftButton);
        QVERIFY(!a->font().strikeOut());
        QCOMPARE(textColor(a), textColor(b));
        // Hidden from the start (a re-filter keeps the flag): struck out as well.
        plot.setCurves({curveOf("a", ramp(1, 10, 1)), curveOf("c", ramp(3, 10, 1), false)});
        QVERIFY(legendLabel(plot, plot.curve("c"))->font().strikeOut());
    }

    void theCursorReadoutBoxHoldsItsWholeText() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        plot.resize(500, 300);
        showAndWait(plot);
        plot.setCurves({curveOf("direct", ramp(2.0, 100.0, 10.0)),
                        curveOf("differencing", ramp(-1.5, 100.0, 10.0))});
        plot.replot();
        QWidget* canvas = plot.canvas();
        auto* zoomer = canvas->findChild<QwtPlotZoomer*>();
        QVERIFY(zoomer != nullptr);
        // At 5 s, and at 9.9 s near the right edge, where the box is pushed back into the canvas.
        const QwtScaleMap timeMap = plot.canvasMap(QwtAxis::XBottom);
        for (const double atS : {5.0, 9.9}) {
            const QPoint at(static_cast<int>(std::lround(timeMap.transform(atS))),
                            canvas->height() / 2);
            QTest::mouseMove(canvas, at);
            QCoreApplication::processEvents();
            const QRect box = zoomer->trackerRect(zoomer->trackerFont());
            const double timeS = timeMap.invTransform(at.x());
            const QStringList lines = plot.readoutAtTime(timeS).split(QLatin1Char('\n'));
            QCOMPARE(lines.size(), 3); // time, direct, differencing
            QVERIFY(lines.last().endsWith(QStringLiteral(" deg/s")));
            const QFontMetrics metrics(zoomer->trackerFont());
            for (const QString& line : lines) {
                // Each line and a border pixel on either side.
                QVERIFY2(metrics.horizontalAdvance(line) + 2 <= box.width(),
                         qPrintable(QStringLiteral("'%1' %2 px in a %3 px box")
                                        .arg(line)
                                        .arg(metrics.horizontalAdvance(line))
                                        .arg(box.width())));
            }
            QVERIFY(lines.size() * metrics.lineSpacing() + 2 <= box.height());
            QVERIFY(canvas->rect().contains(box));
        }
    }

    void yTickLabelsNeverOverlap() {
        // A +-100 deg/s swing on canvases from three to thirty label lines high: adjacent
        // major ticks at least one label height apart (QFontMetrics of the axis font).
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        std::vector<double> t(1001);
        std::vector<double> y(1001);
        for (std::size_t k = 0; k < t.size(); ++k) {
            t[k] = static_cast<double>(k) / 100.0;
            y[k] = 100.0 * std::sin(static_cast<double>(k) / 50.0);
        }
        plot.setCurves({{QStringLiteral("swing"), SeriesView::owning(std::move(t), std::move(y)),
                         vgyro::ui::PlotStyle::channelColor(0), 1.0, true, nullptr}});
        const int lineHeightPx = plot.axisWidget(QwtAxis::YLeft)->fontMetrics().height();
        int tallTicks = 0;
        for (const int heightPx : {110, 160, 260, 600}) {
            plot.resize(500, heightPx);
            QCoreApplication::processEvents();
            const QList<double> ticks =
                plot.axisScaleDiv(QwtAxis::YLeft).ticks(QwtScaleDiv::MajorTick);
            const QwtScaleMap map = plot.canvasMap(QwtAxis::YLeft);
            QVERIFY(ticks.size() >= 2);
            for (qsizetype i = 1; i < ticks.size(); ++i) {
                const double gapPx =
                    std::abs(map.transform(ticks[i]) - map.transform(ticks[i - 1]));
                QVERIFY2(gapPx >= lineHeightPx,
                         qPrintable(QStringLiteral("%1 px between ticks, labels %2 px, canvas %3")
                                        .arg(gapPx)
                                        .arg(lineHeightPx)
                                        .arg(plot.canvas()->height())));
            }
            tallTicks = static_cast<int>(ticks.size());
        }
        QVERIFY(tallTicks >= 5); // a tall canvas keeps a fine scale
    }

    void theYAxisTitleIsOneLineThatFitsItsAxis() {
        // Tall: "rate [deg/s]"; shorter: "deg/s", smaller where needed, or none; never wrapped,
        // never longer than the length Qwt draws it in (the scale less its border distances),
        // measured with the title's own font.
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        QStringList seen;
        for (const int heightPx : {400, 110, 80, 70, 55, 40}) {
            plot.resize(500, heightPx);
            QCoreApplication::processEvents();
            const QwtText title = plot.axisTitle(QwtAxis::YLeft);
            const QwtScaleWidget* scale = plot.axisWidget(QwtAxis::YLeft);
            const int lengthPx =
                scale->height() - scale->startBorderDist() - scale->endBorderDist();
            QVERIFY((title.renderFlags() & Qt::TextWordWrap) == 0);
            QVERIFY2(QFontMetrics(title.font()).horizontalAdvance(title.text()) <= lengthPx,
                     qPrintable(QStringLiteral("'%1' in %2 px").arg(title.text()).arg(lengthPx)));
            QVERIFY(title.font().pointSizeF() >= 6.0);
            seen << title.text();
        }
        QCOMPARE(seen.front(), QStringLiteral("rate [deg/s]"));
        QVERIFY2(seen.contains(QStringLiteral("deg/s")), qPrintable(seen.join(QLatin1Char('|'))));
        plot.resize(500, 400);
        QCoreApplication::processEvents();
        QCOMPARE(plot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("rate [deg/s]"));
        QCOMPARE(plot.axisTitle(QwtAxis::YLeft).font(), plot.font());
    }

    void emptyStateTextShowsWithoutData() {
        TimePlot plot(QStringLiteral("error"), QStringLiteral("deg/s"));
        plot.setEmptyText(QStringLiteral("no reference: errors need a reference"));
        QVERIFY(plot.isShowingEmptyText());
        QCOMPARE(plot.emptyText(), QStringLiteral("no reference: errors need a reference"));
        // No numbers without data: Qwt's default 0..1000 would be numbers of nothing.
        const auto numbersShown = [&plot](QwtAxisId axis) {
            return plot.axisWidget(axis)->palette().color(QPalette::Text).alpha() > 0;
        };
        QVERIFY(!numbersShown(QwtAxis::XBottom));
        QVERIFY(!numbersShown(QwtAxis::YLeft));
        plot.setCurves({curveOf("direct", ramp(1, 10, 1))});
        QVERIFY(!plot.isShowingEmptyText());
        QVERIFY(numbersShown(QwtAxis::XBottom));
        QVERIFY(numbersShown(QwtAxis::YLeft));
        plot.setCurves({curveOf("direct", SeriesView{})});
        QVERIFY(plot.isShowingEmptyText());
        plot.setCurves({});
        QVERIFY(plot.isShowingEmptyText());
    }

    void timeAxisGroupKeepsAxesInStep() {
        TimePlot a(QStringLiteral("rate"), QStringLiteral("deg/s"));
        TimePlot b(QStringLiteral("rate"), QStringLiteral("deg/s"));
        TimePlot c(QStringLiteral("error"), QStringLiteral("deg/s"));
        for (TimePlot* plot : {&a, &b, &c}) {
            showAndWait(*plot);
            plot->setCurves({curveOf("ramp", ramp(1, 100, 10))});
            QCOMPARE(bounds(*plot, QwtAxis::XBottom), std::make_pair(0.0, 10.0));
        }
        vgyro::ui::TimeAxisGroup group;
        group.addPlot(&a);
        group.addPlot(&b);
        group.addPlot(&c);
        QSignalSpy ranges(&group, &vgyro::ui::TimeAxisGroup::rangeChanged);

        // The group's range moves every member.
        group.setRange(2.0, 5.0);
        for (const TimePlot* plot : {&a, &b, &c}) {
            QCOMPARE(bounds(*plot, QwtAxis::XBottom), std::make_pair(2.0, 5.0));
        }
        QCOMPARE(ranges.count(), 1);

        // A rubber-band zoom on b: a and c follow to b's new range.
        QWidget* canvas = b.canvas();
        const QPoint from(canvas->width() / 4, canvas->height() / 4);
        const QPoint to(canvas->width() / 2, 3 * canvas->height() / 4);
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, from);
        QTest::mouseMove(canvas, (from + to) / 2);
        QTest::mouseMove(canvas, to);
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, to);
        const auto zoomed = bounds(b, QwtAxis::XBottom);
        QVERIFY2(zoomed.first > 2.0 && zoomed.second < 5.0 && zoomed.first < zoomed.second,
                 qPrintable(QStringLiteral("%1..%2").arg(zoomed.first).arg(zoomed.second)));
        QVERIFY(b.isZoomed());
        QCOMPARE(bounds(a, QwtAxis::XBottom), zoomed);
        QCOMPARE(bounds(c, QwtAxis::XBottom), zoomed);
        QVERIFY(ranges.count() >= 2);
        QCOMPARE(ranges.last().at(0).toDouble(), zoomed.first);
        QCOMPARE(ranges.last().at(1).toDouble(), zoomed.second);

        // The wheel on c zooms its x axis around the cursor; a and b follow.
        const QPointF centre(c.canvas()->width() / 2.0, c.canvas()->height() / 2.0);
        QWheelEvent wheel(centre, c.canvas()->mapToGlobal(centre), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(c.canvas(), &wheel);
        const auto wheeled = bounds(c, QwtAxis::XBottom);
        QVERIFY(wheeled.second - wheeled.first < zoomed.second - zoomed.first);
        QCOMPARE(bounds(a, QwtAxis::XBottom), wheeled);
        QCOMPARE(bounds(b, QwtAxis::XBottom), wheeled);

        // A reset on a resets them all to the whole data.
        a.resetZoom();
        for (const TimePlot* plot : {&a, &b, &c}) {
            QCOMPARE(bounds(*plot, QwtAxis::XBottom), std::make_pair(0.0, 10.0));
            QVERIFY(!plot->isZoomed());
        }
        QCOMPARE(ranges.last().at(0).toDouble(), 0.0);
        QCOMPARE(ranges.last().at(1).toDouble(), 10.0);
    }

    void stackedCanvasesLineUp() {
        // Tick labels of very different widths (-6 .. 6 and -80000 .. 80000), titles of
        // different lengths and legends with short and long names.
        QWidget column;
        auto* layout = new QVBoxLayout(&column);
        TimePlot narrow(QStringLiteral("error"), QStringLiteral("deg/s"));
        TimePlot wide(QStringLiteral("a much longer quantity name"), QStringLiteral("deg/h"));
        layout->addWidget(&narrow);
        layout->addWidget(&wide);
        narrow.setCurves({curveOf(QStringLiteral("e"), ramp(0.06, 10, 100))});
        wide.setCurves(
            {curveOf(QStringLiteral("direct q_omega=1e+04 and more"), ramp(800.0, 10, 100))});
        vgyro::ui::CanvasAligner aligner;
        aligner.addPlot(&narrow);
        aligner.addPlot(&wide);
        column.resize(900, 700);
        showAndWait(column);
        QTRY_COMPARE(narrow.canvas()->mapTo(&column, QPoint(0, 0)).x(),
                     wide.canvas()->mapTo(&column, QPoint(0, 0)).x());
        QCOMPARE(narrow.canvas()->width(), wide.canvas()->width());
        // And again after the data change the labels' widths.
        narrow.setCurves({curveOf(QStringLiteral("e"), ramp(5000.0, 10, 100))});
        wide.setCurves({curveOf(QStringLiteral("d"), ramp(0.001, 10, 100))});
        QTRY_COMPARE(narrow.canvas()->mapTo(&column, QPoint(0, 0)).x(),
                     wide.canvas()->mapTo(&column, QPoint(0, 0)).x());
        QCOMPARE(narrow.canvas()->width(), wide.canvas()->width());
    }

    void setTimeRangeDoesNotEcho() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        plot.setCurves({curveOf("ramp", ramp(1, 100, 10))});
        QSignalSpy changes(&plot, &TimePlot::timeRangeChanged);
        plot.setTimeRange(1.0, 3.0);
        QCOMPARE(changes.count(), 0);
        QCOMPARE(plot.visibleTimeRange().t0S, 1.0);
        QCOMPARE(plot.visibleTimeRange().t1S, 3.0);
        QVERIFY(plot.isZoomed());
        // New data keep the zoomed view.
        plot.setCurves({curveOf("ramp", ramp(2, 100, 20))});
        QCOMPARE(bounds(plot, QwtAxis::XBottom), std::make_pair(1.0, 3.0));
        // A reset shows the new data's span and is announced.
        plot.resetZoom();
        QCOMPARE(bounds(plot, QwtAxis::XBottom), std::make_pair(0.0, 20.0));
        QCOMPARE(changes.count(), 1);
    }

    void cursorReadoutShowsNearestSamples() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        // y = 2 t at 100 Hz over 0..10 s; at t = 3.456 s the nearest sample is t = 3.46 s,
        // y = 6.92; y = -t from 0 to 5 s only.
        plot.setCurves({curveOf("direct", ramp(2.0, 100.0, 10.0)),
                        curveOf("short", ramp(-1.0, 100.0, 5.0)),
                        curveOf("hidden", ramp(5.0, 100.0, 10.0), false)});
        QCOMPARE(plot.readoutAtTime(3.456),
                 QStringLiteral("t = 3.456 s\ndirect: 6.92 deg/s\nshort: -3.46 deg/s"));
        // Past the end of "short" only "direct" has a value.
        QCOMPARE(plot.readoutText(QPointF(7.001, 0.0)),
                 QStringLiteral("t = 7.001 s\ndirect: 14 deg/s"));
    }

    void aWidePolylineStrokedAsSegmentsDiffersOnlyAtAFewCornerPixels() {
        // An envelope as the time plots draw it: a low and a high point per pixel column,
        // spans of 5 to 25 px over a slow swing, 1100 columns, the 1.5 px pen of the estimates.
        QPolygonF envelope;
        for (int column = 0; column < 1100; ++column) {
            const double c = static_cast<double>(column);
            double low = 200.0 + 80.0 * std::sin(0.05 * c) + 30.0 * std::sin(1.7 * c);
            double high = low + 5.0 + 20.0 * std::abs(std::sin(0.9 * c));
            if (column % 2 == 1) {
                std::swap(low, high);
            }
            envelope << QPointF(c + 0.3, low) << QPointF(c + 0.3, high);
        }
        const QPen pen(QColor(200, 30, 30), 1.5);
        const auto render = [&](const auto& stroke) {
            QImage image(1200, 500, QImage::Format_ARGB32_Premultiplied);
            image.fill(Qt::transparent);
            QPainter painter(&image);
            painter.setPen(pen);
            stroke(painter);
            return image;
        };
        const QImage asBefore =
            render([&](QPainter& p) { QwtPainter::drawPolyline(&p, envelope); });
        const QImage asSegments =
            render([&](QPainter& p) { vgyro::ui::strokePolyline(p, envelope); });
        const QRgb red = QColor(200, 30, 30).rgba();
        const auto inkedInBoth = [&](int x, int y) {
            return x >= 0 && y >= 0 && x < asBefore.width() && y < asBefore.height() &&
                   qAlpha(asBefore.pixel(x, y)) != 0 && qAlpha(asSegments.pixel(x, y)) != 0;
        };
        long inked = 0;
        long differing = 0;
        long detached = 0; // differing pixels without a neighbour inked in both images
        for (int y = 0; y < asBefore.height(); ++y) {
            for (int x = 0; x < asBefore.width(); ++x) {
                const QRgb before = asBefore.pixel(x, y);
                const QRgb now = asSegments.pixel(x, y);
                QVERIFY(now == red || qAlpha(now) == 0); // the pen's colour or nothing
                inked += qAlpha(before) != 0 ? 1 : 0;
                if (before == now) {
                    continue;
                }
                ++differing;
                bool touches = false;
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        touches = touches || inkedInBoth(x + dx, y + dy);
                    }
                }
                detached += touches ? 0 : 1;
            }
        }
        // Each differing pixel is at the edge of the stroke both draw: the line moves by at
        // most a pixel there, and in few places.
        QVERIFY(inked > 40000);
        QVERIFY2(static_cast<double>(differing) <= 0.005 * static_cast<double>(inked),
                 qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(differing).arg(inked)));
        QCOMPARE(detached, 0L);
        // A vector device (an export) gets the polyline itself, joins and all.
        QPicture picture;
        {
            QPainter recorder(&picture);
            recorder.setPen(pen);
            vgyro::ui::strokePolyline(recorder, envelope);
        }
        const QImage replayed = render([&](QPainter& p) { p.drawPicture(0, 0, picture); });
        const QImage polyline = render([&](QPainter& p) { p.drawPolyline(envelope); });
        QCOMPARE(replayed, polyline);
    }

    void decimationKeepsASingleSampleSpike() {
        // 1e6 samples of 0 with one sample of 10 in the middle.
        constexpr std::size_t n = 1000000;
        std::vector<double> t(n);
        std::vector<double> y(n, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
            t[k] = static_cast<double>(k) * 1e-3;
        }
        y[n / 2 + 123] = 10.0;
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        const QColor pen(0, 0, 255);
        plot.setCurves(
            {{"spiky", SeriesView::owning(std::move(t), std::move(y)), pen, 1.0, true, nullptr}});
        const QwtPlotCurve* curve = plot.curve("spiky");
        QVERIFY(curve->testPaintAttribute(QwtPlotCurve::FilterPointsAggressive));

        // The points Qwt paints on a raster device: a few per pixel column, the spike kept.
        const QwtScaleMap xMap = plot.canvasMap(QwtAxis::XBottom);
        const QwtScaleMap yMap = plot.canvasMap(QwtAxis::YLeft);
        QwtPointMapper mapper;
        mapper.setFlag(QwtPointMapper::RoundPoints, true);
        mapper.setFlag(QwtPointMapper::WeedOutIntermediatePoints, true);
        mapper.setFlag(QwtPointMapper::WeedOutPoints, true);
        const QPolygonF painted =
            mapper.toPolygonF(xMap, yMap, curve->data(), 0, static_cast<int>(n) - 1);
        const int columns = plot.canvas()->width();
        QVERIFY2(painted.size() <= 4 * (columns + 2),
                 qPrintable(
                     QStringLiteral("%1 points for %2 columns").arg(painted.size()).arg(columns)));
        const double spikeRow = std::round(yMap.transform(10.0));
        double highest = std::numeric_limits<double>::infinity();
        for (const QPointF& p : painted) {
            highest = std::min(highest, p.y());
        }
        QCOMPARE(highest, spikeRow);

        // The rendered canvas: the blue curve reaches the spike's row.
        const QImage image = plot.canvas()->grab().toImage();
        const int topRow = topBlueRow(image);
        QVERIFY2(
            std::abs(topRow - spikeRow) <= 1.0,
            qPrintable(
                QStringLiteral("top of curve at row %1, spike at %2").arg(topRow).arg(spikeRow)));
    }

    void newDataForTheSameCurvesKeepTheItemsAndRedrawTheEnvelope() {
        // 1e6 samples: drawn from the min/max envelope. First flat, then with a spike of 10.
        constexpr std::size_t n = 1000000;
        const auto series = [](double spikeDps) {
            std::vector<double> t(n);
            std::vector<double> y(n, 0.0);
            for (std::size_t k = 0; k < n; ++k) {
                t[k] = static_cast<double>(k) * 1e-3;
            }
            y[n / 3] = spikeDps;
            return SeriesView::owning(std::move(t), std::move(y));
        };
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        const QColor pen(0, 0, 255);
        plot.setCurves({{"live", series(-1.0), pen, 1.0, true, nullptr}});
        (void)plot.canvas()->grab(); // builds the envelope of the first data
        const QwtPlotCurve* before = plot.curve("live");
        plot.setCurves({{"live", series(10.0), pen, 1.0, true, nullptr}});
        QCOMPARE(plot.curve("live"), before);                            // the same item, new data
        QCOMPARE(plot.curve("live")->data()->boundingRect().top(), 0.0); // 0 .. 10 deg/s
        const double spikeRow = std::round(plot.canvasMap(QwtAxis::YLeft).transform(10.0));
        const QImage image = plot.canvas()->grab().toImage();
        const int topRow = topBlueRow(image);
        QVERIFY2(
            std::abs(topRow - spikeRow) <= 1.0,
            qPrintable(QStringLiteral("top at row %1, spike at %2").arg(topRow).arg(spikeRow)));
    }

    void aCurveDrawnAgainAsLatelyIsBlendedFromItsImage() {
        const SeriesView series = ramp(1.0, 10.0, 100.0);
        QwtScaleMap xMap;
        xMap.setScaleInterval(0.0, 100.0);
        xMap.setPaintInterval(0.0, 200.0);
        QwtScaleMap yMap;
        yMap.setScaleInterval(0.0, 100.0);
        yMap.setPaintInterval(100.0, 0.0);
        const QRectF rect(0.0, 0.0, 200.0, 100.0);
        const QPen pen(QColor(0, 0, 255), 1.5);
        int renders = 0;
        const auto render = [&](QPainter& painter) {
            ++renders;
            painter.setPen(pen);
            painter.drawLine(QPointF(0.0, 100.0), QPointF(200.0, 0.0));
        };
        vgyro::ui::CurveLayer layer;
        const auto drawOnWhite = [&](bool onCanvas, const SeriesView& data) {
            QImage target(200, 100, QImage::Format_ARGB32_Premultiplied);
            target.fill(Qt::white);
            QPainter painter(&target);
            painter.setRenderHint(QPainter::Antialiasing);
            layer.draw(painter, onCanvas, {data, pen, xMap, yMap, rect, painter}, render);
            return target;
        };
        const QImage direct = drawOnWhite(true, series);
        QCOMPARE(renders, 1); // drawn once: no image yet
        const QImage second = drawOnWhite(true, series);
        QCOMPARE(renders, 2); // into the image, then blended
        QVERIFY(!layer.lastDrawnFromImage());
        const QImage third = drawOnWhite(true, series);
        QCOMPARE(renders, 2); // from the image alone
        QVERIFY(layer.lastDrawnFromImage());
        QCOMPARE(third, second);
        // Blending the image over white is the direct drawing up to rounding (1 of 255).
        int worst = 0;
        for (int y = 0; y < direct.height(); ++y) {
            for (int x = 0; x < direct.width(); ++x) {
                const QColor a = direct.pixelColor(x, y);
                const QColor b = third.pixelColor(x, y);
                worst = std::max({worst, std::abs(a.red() - b.red()),
                                  std::abs(a.green() - b.green()), std::abs(a.blue() - b.blue())});
            }
        }
        QVERIFY2(worst <= 1, qPrintable(QString::number(worst)));
        // Other data are drawn directly; coming back to the first (a step back to a recent
        // q_omega) blends its image.
        const SeriesView other = ramp(1.0, 10.0, 100.0);
        (void)drawOnWhite(true, other);
        QCOMPARE(renders, 3);
        QVERIFY(!layer.lastDrawnFromImage());
        QCOMPARE(drawOnWhite(true, series), second);
        QCOMPARE(renders, 3);
        QVERIFY(layer.lastDrawnFromImage());
        // Only the last kRecentDrawings ways are remembered.
        std::vector<SeriesView> newer;
        for (std::size_t i = 0; i < vgyro::ui::CurveLayer::kRecentDrawings; ++i) {
            newer.push_back(ramp(1.0, 10.0, 100.0));
            (void)drawOnWhite(true, newer.back());
        }
        QCOMPARE(renders, 3 + static_cast<int>(vgyro::ui::CurveLayer::kRecentDrawings));
        (void)drawOnWhite(true, series);
        QVERIFY(!layer.lastDrawnFromImage()); // forgotten: drawn directly again
        // Another device than the canvas (an export): always drawn directly.
        const int before = renders;
        (void)drawOnWhite(false, series);
        (void)drawOnWhite(false, series);
        QCOMPARE(renders, before + 2);
        QVERIFY(!layer.lastDrawnFromImage());
    }

    void anUnchangedCurveOnTheCanvasIsDrawnFromItsImage() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        const SeriesView gyro = ramp(1.0, 10.0, 100.0);
        const auto show = [&](const SeriesView& estimate) {
            plot.setCurves({{"gyro", gyro, QColor(0, 0, 255), 1.5, true, nullptr},
                            {"estimate", estimate, QColor(255, 0, 0), 1.5, true, nullptr}});
            plot.replot();
            return plot.canvas()->grab().toImage();
        };
        const QImage first = show(ramp(0.5, 10.0, 100.0));
        (void)show(ramp(0.5, 10.0, 100.0));
        const QImage third = show(ramp(0.5, 10.0, 100.0));
        QVERIFY(plot.curveDrawnFromImage("gyro"));      // the same series three times
        QVERIFY(!plot.curveDrawnFromImage("estimate")); // a new series each time
        QCOMPARE(third.size(), first.size());
        int differing = 0;
        for (int y = 0; y < first.height(); ++y) {
            for (int x = 0; x < first.width(); ++x) {
                const QColor a = first.pixelColor(x, y);
                const QColor b = third.pixelColor(x, y);
                if (std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                              std::abs(a.blue() - b.blue())}) > 1) {
                    ++differing;
                }
            }
        }
        QCOMPARE(differing, 0);
    }

    void theSameCurvesOverTheSameDataDoNotReplot() {
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        PaintCounter paints;
        plot.canvas()->installEventFilter(&paints);
        const SeriesView gyro = ramp(1.0, 10.0, 100.0);
        const vgyro::SeriesSummaryPtr summary = vgyro::summarize(gyro);
        const auto curves = [&](const SeriesView& estimate) {
            return std::vector<TimeCurve>{
                {"gyro", gyro, QColor(0, 0, 255), 1.0, true, summary},
                {"estimate", estimate, QColor(255, 0, 0), 1.0, true, summary}};
        };
        const SeriesView estimate = ramp(0.5, 10.0, 100.0);
        plot.setCurves(curves(estimate));
        QTRY_VERIFY(paints.count > 0);
        const int before = paints.count;
        plot.setCurves(curves(estimate)); // what a q_omega move gives the plots it leaves
        QTest::qWait(50);
        QCOMPARE(paints.count, before);
        plot.setCurves(curves(ramp(0.5, 10.0, 100.0))); // equal values, another series
        QTRY_VERIFY(paints.count > before);
    }

    void zoomedCurveReachesBothCanvasEdges() {
        // y = t at 1 Hz; the view 40.5..59.5 s starts and ends between samples, so only the
        // samples beyond the view (t = 40 s and 60 s) carry the line to the edges.
        TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        showAndWait(plot);
        plot.setCurves({{"ramp", ramp(1.0, 1.0, 100.0), QColor(0, 0, 255), 1.0, true, nullptr}});
        plot.setTimeRange(40.5, 59.5);
        const QImage image = plot.canvas()->grab().toImage();
        const auto blueInColumns = [&image](int first, int last) {
            for (int col = first; col <= last; ++col) {
                for (int row = 0; row < image.height(); ++row) {
                    const QColor c = image.pixelColor(col, row);
                    if (c.blue() > 200 && c.red() < 60 && c.green() < 60) {
                        return true;
                    }
                }
            }
            return false;
        };
        QVERIFY(blueInColumns(0, 3));
        QVERIFY(blueInColumns(image.width() - 4, image.width() - 1));
    }

    void bodePlotHasLogAxesAndBothCurves() {
        const vgyro::GyroArrayModel array = vgyro::GyroArrayModel::identical(6, 200.0, 6.0, 100.0);
        const std::vector<double> f = vgyro::logSpacedFrequencies(1e-3, 100.0, 20);
        std::vector<vgyro::ui::BodeCurveSpec> specs;
        for (const double q : {1e3, 1e4}) {
            const vgyro::BodeCurve c = vgyro::bode(vgyro::ContinuousDirectResponse(array, q), f);
            specs.push_back(
                {QStringLiteral("direct q=%1").arg(q), c.frequencyHz, c.magnitudeDb, c.phaseDeg,
                 vgyro::ui::PlotStyle::roleColor(vgyro::ui::SeriesRole::Direct), q == 1e4});
        }
        const std::vector<double> magnitude = specs[1].magnitudeDb;
        const std::vector<double> phase = specs[1].phaseDeg;
        vgyro::ui::BodePlot plot;
        plot.setResponses(specs);
        plot.setBandwidthMarkers({{QStringLiteral("10 Hz"), 10.0, QColor(Qt::red)}});

        const QwtPlot& magnitudePlot = *plot.magnitudePlot();
        const QwtPlot& phasePlot = *plot.phasePlot();
        for (const QwtPlot* p : {&magnitudePlot, &phasePlot}) {
            QVERIFY(dynamic_cast<const QwtLogScaleEngine*>(p->axisScaleEngine(QwtAxis::XBottom)));
            QVERIFY(!dynamic_cast<const QwtLogScaleEngine*>(p->axisScaleEngine(QwtAxis::YLeft)));
            QVERIFY(!p->isAxisVisible(QwtAxis::YRight)); // one quantity per plot
            QCOMPARE(p->axisTitle(QwtAxis::XBottom).text(), QStringLiteral("frequency [Hz]"));
        }
        QCOMPARE(magnitudePlot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("magnitude [dB]"));
        QCOMPARE(phasePlot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("phase [deg]"));
        QCOMPARE(plot.magnitudeCurve(1)->plot(), &magnitudePlot);
        QCOMPARE(plot.phaseCurve(1)->plot(), &phasePlot);
        QCOMPARE(plot.responseCount(), 2);
        QCOMPARE(plot.magnitudeCurve(1)->dataSize(), f.size());
        QCOMPARE(plot.magnitudeCurve(1)->sample(5), QPointF(f[5], magnitude[5]));
        QCOMPARE(plot.phaseCurve(1)->sample(5), QPointF(f[5], phase[5]));
        QCOMPARE(plot.phaseCurve(1)->yAxis(), QwtAxisId(QwtAxis::YLeft));
        QCOMPARE(plot.magnitudeCurve(1)->pen().widthF(), 2.0); // strong
        QCOMPARE(plot.magnitudeCurve(0)->pen().widthF(), 1.0); // faint
        // The whole decade range is on the axis (log axis: bounds are powers of ten or data).
        const auto x = bounds(magnitudePlot, QwtAxis::XBottom);
        QVERIFY(x.first <= 1e-3 && x.second >= 100.0);
        QCOMPARE(bounds(phasePlot, QwtAxis::XBottom), x);
        QCOMPARE(plot.bandwidthMarkers().size(), std::size_t{1});
        QCOMPARE(plot.bandwidthMarkers()[0]->xValue(), 10.0);

        // The readout at a frequency point shows that point's magnitude and phase.
        const QString readout = plot.readoutAtFrequency(f[30]);
        QVERIFY2(readout.contains(QStringLiteral("direct q=10000: %1 dB, %2 deg")
                                      .arg(magnitude[30], 0, 'f', 2)
                                      .arg(phase[30], 0, 'f', 1)),
                 qPrintable(readout));

        // Hiding a response from either legend hides it in both plots.
        QwtLegendLabel* label = legendLabel(*plot.magnitudePlot(), plot.magnitudeCurve(0));
        QVERIFY(label != nullptr);
        showAndWait(plot);
        QTest::mouseClick(label, Qt::LeftButton);
        QVERIFY(!plot.magnitudeCurve(0)->isVisible());
        QVERIFY(!plot.phaseCurve(0)->isVisible());
        QwtLegendLabel* phaseLabel = legendLabel(*plot.phasePlot(), plot.phaseCurve(0));
        QVERIFY(phaseLabel != nullptr && !phaseLabel->isChecked());
        QTest::mouseClick(phaseLabel, Qt::LeftButton);
        QVERIFY(plot.magnitudeCurve(0)->isVisible());
        QVERIFY(legendChecked(*plot.magnitudePlot(), plot.magnitudeCurve(0)));

        specs[0].phaseDeg.pop_back();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, plot.setResponses(specs));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 plot.setBandwidthMarkers({{QStringLiteral("dc"), 0.0, QColor()}}));
    }

    void allanPlotDrawsBarsAndExactFitLines() {
        const double arwDps = 0.01;
        const double rrwDps = 0.002;
        const vgyro::AllanCurve curve = syntheticAllan(arwDps, rrwDps);
        vgyro::ui::AllanPlot plot;
        plot.setChannels({{QStringLiteral("gyro1"), curve, syntheticFit(curve, arwDps, rrwDps),
                           vgyro::ui::PlotStyle::channelColor(0)},
                          {QStringLiteral("gyro2"), curve, vgyro::NoiseFit{},
                           vgyro::ui::PlotStyle::channelColor(1)}});
        QVERIFY(dynamic_cast<const QwtLogScaleEngine*>(plot.axisScaleEngine(QwtAxis::XBottom)));
        QVERIFY(dynamic_cast<const QwtLogScaleEngine*>(plot.axisScaleEngine(QwtAxis::YLeft)));
        QCOMPARE(plot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("Allan deviation [deg/h]"));

        // One error bar per tau, in deg/h.
        const QwtPlotIntervalCurve* bars = plot.errorBars(0);
        QCOMPARE(bars->dataSize(), curve.tauS.size());
        QCOMPARE(bars->symbol()->style(), QwtIntervalSymbol::Bar);
        QCOMPARE(bars->sample(4).value, curve.tauS[4]);
        QCOMPARE(bars->sample(4).interval.minValue(), curve.lowerDps[4] * 3600.0);
        QCOMPARE(bars->sample(4).interval.maxValue(), curve.upperDps[4] * 3600.0);
        QCOMPARE(plot.adevCurve(0)->sample(4).y(), curve.adevDps[4] * 3600.0);

        // The ARW line has log-log slope -1/2 and passes through N [deg/h] at tau = 1 s; the
        // RRW line slope +1/2 and K [deg/h] at tau = 3 s.
        const auto checkLine = [](const QwtPlotCurve* line, double slope, double tauRef,
                                  double valueRef) {
            QVERIFY(line->dataSize() >= 2);
            for (int i = 1; i < static_cast<int>(line->dataSize()); ++i) {
                const QPointF a = line->sample(i - 1);
                const QPointF b = line->sample(i);
                const double measured = std::log(b.y() / a.y()) / std::log(b.x() / a.x());
                QVERIFY2(std::abs(measured - slope) < 1e-12, qPrintable(QString::number(measured)));
                const double atRef = a.y() * std::pow(tauRef / a.x(), slope);
                QVERIFY(std::abs(atRef / valueRef - 1.0) < 1e-12);
            }
            QCOMPARE(line->pen().style(), Qt::DashLine);
        };
        checkLine(plot.fitLine(0, vgyro::ui::NoiseTerm::Arw), -0.5, 1.0, arwDps * 3600.0);
        checkLine(plot.fitLine(0, vgyro::ui::NoiseTerm::Rrw), 0.5, 3.0, rrwDps * 3600.0);
        QCOMPARE(plot.fitLine(1, vgyro::ui::NoiseTerm::Arw)->dataSize(), size_t{0});

        // The active channel's bands cover its fitted points: half a log step (10^0.05)
        // beyond the first and the last.
        const QwtPlotZoneItem* arwBand = plot.fitBand(vgyro::ui::NoiseTerm::Arw);
        QVERIFY(arwBand->isVisible());
        QVERIFY(std::abs(arwBand->interval().minValue() - std::pow(10.0, -0.05)) < 1e-12);
        QVERIFY(std::abs(arwBand->interval().maxValue() - std::pow(10.0, 0.85)) < 1e-12);
        const QwtPlotZoneItem* rrwBand = plot.fitBand(vgyro::ui::NoiseTerm::Rrw);
        QVERIFY(std::abs(rrwBand->interval().minValue() - std::pow(10.0, 2.35)) < 1e-9);
        QVERIFY(std::abs(rrwBand->interval().maxValue() - std::pow(10.0, 3.05)) < 1e-9);

        // gyro2 has no fit: making it active hides the bands.
        plot.setActiveChannel(1);
        QVERIFY(!arwBand->isVisible());
        plot.setActiveChannel(0);
        QVERIFY(arwBand->isVisible());

        const QString readout = plot.readoutAtTau(1.05);
        QVERIFY2(readout.startsWith(QStringLiteral("tau = 1.05 s\ngyro1: %1 deg/h at 1 s")
                                        .arg(curve.adevDps[0] * 3600.0, 0, 'g', 4)),
                 qPrintable(readout));

        vgyro::AllanCurve bad = curve;
        bad.adevDps[3] = 0.0;
        try {
            plot.setChannels({{QStringLiteral("broken"), bad, {}, QColor(Qt::black)}});
            QFAIL("a zero ADEV was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(
                QString::fromUtf8(e.what()).contains(QStringLiteral("'broken': ADEV at point 4")),
                e.what());
        }
    }

    void allanFitRegionIsDraggable() {
        qRegisterMetaType<vgyro::ui::NoiseTerm>();
        qRegisterMetaType<vgyro::TauBounds>();
        const vgyro::AllanCurve curve = syntheticAllan(0.01, 0.002);
        vgyro::ui::AllanPlot plot;
        showAndWait(plot);
        plot.setChannels({{QStringLiteral("gyro1"), curve, syntheticFit(curve, 0.01, 0.002),
                           vgyro::ui::PlotStyle::channelColor(0)},
                          {QStringLiteral("gyro2"), curve, syntheticFit(curve, 0.01, 0.002),
                           vgyro::ui::PlotStyle::channelColor(1)}});
        QSignalSpy regions(&plot, &vgyro::ui::AllanPlot::fitRegionChanged);

        const QwtPlotZoneItem* band = plot.fitBand(vgyro::ui::NoiseTerm::Arw);
        const double oldMinTauS = band->interval().minValue();
        const QwtScaleMap xMap = plot.canvasMap(QwtAxis::XBottom);
        const int edgePx =
            static_cast<int>(std::lround(xMap.transform(band->interval().maxValue())));
        const int y = plot.canvas()->height() / 2;
        QWidget* canvas = plot.canvas();
        QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(edgePx, y));
        QTest::mouseMove(canvas, QPoint(edgePx + 20, y));
        QTest::mouseMove(canvas, QPoint(edgePx + 40, y));
        QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(edgePx + 40, y));

        QCOMPARE(regions.count(), 1);
        QCOMPARE(regions[0][0].toInt(), 0);
        QCOMPARE(regions[0][1].value<vgyro::ui::NoiseTerm>(), vgyro::ui::NoiseTerm::Arw);
        const auto dragged = regions[0][2].value<vgyro::TauBounds>();
        QCOMPARE(dragged.minTauS, oldMinTauS);
        const double expectedMax = xMap.invTransform(edgePx + 40);
        QVERIFY2(std::abs(dragged.maxTauS / expectedMax - 1.0) < 1e-9,
                 qPrintable(QStringLiteral("%1 vs %2").arg(dragged.maxTauS).arg(expectedMax)));
        QVERIFY(!plot.isZoomed()); // the press went to the band, not to the zoomer

        // A click far from every curve changes nothing; a click on a visible curve makes its
        // channel the active one (the two curves coincide, so gyro2 is hidden first).
        const QwtScaleMap yMap = plot.canvasMap(QwtAxis::YLeft);
        const QPoint onCurve(
            static_cast<int>(std::lround(xMap.transform(curve.tauS[15]))),
            static_cast<int>(std::lround(yMap.transform(curve.adevDps[15] * 3600.0))));
        plot.setActiveChannel(1);
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
        QCOMPARE(plot.activeChannel(), 1);
        QTest::mouseClick(legendLabel(plot, plot.adevCurve(1)), Qt::LeftButton); // hide gyro2
        QVERIFY(!plot.adevCurve(1)->isVisible());
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, onCurve);
        QCOMPARE(plot.activeChannel(), 0);
    }

    void everyPlotExportsToPng() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        TimePlot time(QStringLiteral("rate"), QStringLiteral("deg/s"));
        time.setCurves({curveOf("ramp", ramp(1, 100, 10))});
        vgyro::ui::BodePlot bode;
        bode.setResponses({{QStringLiteral("line"),
                            {0.1, 1.0, 10.0},
                            {0.0, -3.0, -20.0},
                            {0.0, -45.0, -84.0},
                            QColor(Qt::blue),
                            true}});
        vgyro::ui::AllanPlot allan;
        const vgyro::AllanCurve curve = syntheticAllan(0.01, 0.002);
        allan.setChannels({{QStringLiteral("gyro1"), curve, syntheticFit(curve, 0.01, 0.002),
                            vgyro::ui::PlotStyle::channelColor(0)}});
        TimePlot empty(QStringLiteral("error"), QStringLiteral("deg/s"));
        const std::vector<std::pair<QwtPlot*, QString>> plots = {
            {&time, "time.png"},
            {bode.magnitudePlot(), "bode.png"},
            {bode.phasePlot(), "bode-phase.png"},
            {&allan, "allan.png"},
            {&empty, "empty.png"}};
        for (const auto& [plot, name] : plots) {
            const QString path = dir.filePath(name);
            vgyro::ui::exportPlot(*plot, path, {120.0, 80.0, 100});
            QImage image;
            QVERIFY(image.load(path, "PNG"));
            QCOMPARE(image.size(), QSize(472, 315));
            // The empty plot has only its text to show.
            const int minimumInk = plot == &empty ? 300 : 2000;
            QVERIFY2(inkedPixels(image) > minimumInk,
                     qPrintable(QStringLiteral("%1: %2 pixels").arg(name).arg(inkedPixels(image))));
        }
    }
};

QTEST_MAIN(PlotsTest)
#include "plots_test.moc"
