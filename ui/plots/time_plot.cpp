#include "ui/plots/time_plot.hpp"

#include "ui/plots/curve_layer.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/polyline_stroke.hpp"
#include "ui/plots/series_data.hpp"

#include <QFontMetrics>
#include <QHash>
#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <QResizeEvent>
#include <algorithm>
#include <cmath>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>

namespace vgyro::ui {

namespace {

// The y axis' major ticks about this many label lines apart; at least 2 steps (with one, the
// axis rounds out to twice the data's range), at most Qwt's default of 8.
constexpr double kYTickSpacingLines = 1.5;
constexpr int kMinYSteps = 2;
constexpr double kMinAxisTitlePt = 6.0; // a y axis title shrinks to fit down to this size
constexpr int kAxisTitleMarginPx = 2;   // kept free at either end of it
constexpr int kMaxYSteps = 8;
// The canvas note: its background lets the curves behind show a little, as the readout's.
constexpr int kNoteBackgroundAlpha = 225;
constexpr int kNoteMarginPx = 4;
constexpr double kNoteZ = 900.0; // above the curves, below the empty-state text

// A curve over an ascending time axis that maps only the samples inside the visible time
// range (and one beyond each end, so the line reaches the canvas edges): a zoom into a few
// seconds of an hour-long recording costs the samples shown, not all of them. When many
// samples share each pixel column, it draws the series' min/max envelope instead, so a whole
// hour replots in a fraction of a millisecond and still shows every extreme. A replot that
// leaves the curve as it was blends its last rendering (CurveLayer).
class TimeSeriesCurve final : public QwtPlotCurve {
public:
    using QwtPlotCurve::QwtPlotCurve;

    bool lastDrawnFromImage() const { return layer_.lastDrawnFromImage(); }

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
              const QRectF& canvasRect) const override {
        const SeriesView* view = seriesViewOf(*this);
        if (view == nullptr || plot() == nullptr) {
            QwtPlotCurve::draw(painter, xMap, yMap, canvasRect);
            return;
        }
        layer_.draw(*painter, drawsOnCanvas(*painter, *plot()),
                    {*view, pen(), xMap, yMap, canvasRect, *painter},
                    [&](QPainter& target) { QwtPlotCurve::draw(&target, xMap, yMap, canvasRect); });
    }

protected:
    void drawSeries(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                    const QRectF& canvasRect, int from, int to) const override {
        const SeriesView* view = seriesViewOf(*this);
        const SeriesSummary* summary = seriesSummaryOf(*this);
        if (view != nullptr && !view->empty()) {
            const double t0 = std::min(xMap.s1(), xMap.s2());
            const double t1 = std::max(xMap.s1(), xMap.s2());
            const auto first = static_cast<int>(lowerBoundIndex(view->x, view->count, t0)) - 1;
            const auto last = static_cast<int>(upperBoundIndex(view->x, view->count, t1));
            from = std::max(from, first);
            to = to < 0 ? last : std::min(to, last);
            to = std::min(to, static_cast<int>(view->count) - 1);
            const double pixels = std::abs(xMap.p2() - xMap.p1());
            if (summary != nullptr && summary->envelopeCovers(view->count) &&
                to - from > SeriesSummary::kEnvelopeBin * pixels) {
                drawEnvelope(painter, xMap, yMap, *view, *summary, t0, t1);
                return;
            }
        }
        QwtPlotCurve::drawSeries(painter, xMap, yMap, canvasRect, std::max(from, 0), to);
    }

private:
    void drawEnvelope(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                      const SeriesView& view, const SeriesSummary& summary, double t0,
                      double t1) const {
        // The envelope's samples from t0 to t1 and one beyond each end (the nearest with a
        // finite value), so the line reaches the canvas edges.
        const std::ptrdiff_t atT0 = lowerBoundIndex(view.x, view.count, t0);
        const std::ptrdiff_t atT1 = lowerBoundIndex(view.x, view.count, t1);
        const std::ptrdiff_t before = summary.envelopeSampleBefore(atT0);
        const std::ptrdiff_t after = summary.envelopeSampleFrom(atT1);
        // At most the lowest and the highest point of every pixel column: a thick pen
        // strokes a few thousand segments, not the whole envelope.
        QPolygonF polyline;
        polyline.reserve(4 * static_cast<qsizetype>(std::abs(xMap.p2() - xMap.p1()) + 2));
        long column = 0;
        QPointF low;
        QPointF high;
        bool lowFirst = true;
        bool open = false;
        const auto flush = [&] { polyline << (lowFirst ? low : high) << (lowFirst ? high : low); };
        summary.forEachEnvelopeSample(
            view, before < 0 ? atT0 : before, after < 0 ? view.count : after + 1,
            [&](std::ptrdiff_t i) {
                const QPointF pixel(xMap.transform(view.xAt(i)), yMap.transform(view.yAt(i)));
                const long c = std::lround(std::floor(pixel.x()));
                if (!open || c != column) {
                    if (open) {
                        flush();
                    }
                    column = c;
                    low = high = pixel;
                    lowFirst = true;
                    open = true;
                } else if (pixel.y() > low.y()) { // screen y grows downwards: a lower value
                    low = pixel;
                    lowFirst = false;
                } else if (pixel.y() < high.y()) {
                    high = pixel;
                    lowFirst = true;
                }
            });
        if (open) {
            flush();
        }
        painter->setPen(pen());
        strokePolyline(*painter, polyline);
    }

    mutable CurveLayer layer_; // drawing is const in Qwt; the layer only remembers it
};

} // namespace

TimePlot::TimePlot(const QString& yQuantity, const QString& yUnit, QWidget* parent)
    : InteractivePlot(parent)
    , yQuantity_(yQuantity)
    , yUnit_(yUnit)
    , note_(new QwtPlotTextLabel()) {
    note_->setZ(kNoteZ);
    note_->setMargin(kNoteMarginPx);
    note_->setVisible(false);
    note_->attach(this);
    setTimeAxisTitleShown(true);
    setAxisTitle(QwtAxis::YLeft, QStringLiteral("%1 [%2]").arg(yQuantity, yUnit));
    setYFollowsVisibleX(true); // a linked zoom in time shows the curves, not a flat line
    // The time axis spans exactly the data (no rounding out to whole ticks), so plots of the
    // same recording agree on their whole range.
    axisScaleEngine(QwtAxis::XBottom)->setAttribute(QwtScaleEngine::Floating, true);
    connect(axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
            &TimePlot::onTimeScaleChanged);
    setHasData(false);
}

namespace {

// A curve's data: the series with its summary (made here when the caller has none).
SeriesData* seriesDataOf(TimeCurve& spec) {
    SeriesSummaryPtr summary = spec.summary ? spec.summary : summarize(spec.series);
    return new SeriesData(std::move(spec.series), std::move(summary));
}

} // namespace

void TimePlot::setCanvasNote(const QString& text) {
    if (text == canvasNote()) {
        return; // a live frame sets the same note again
    }
    QwtText label(text);
    label.setFont(font());
    label.setColor(palette().color(QPalette::WindowText));
    label.setBackgroundBrush(
        PlotStyle::withAlpha(PlotStyle::canvasBackground(), kNoteBackgroundAlpha));
    label.setBorderPen(QPen(PlotStyle::guideColor()));
    label.setBorderRadius(0.0);
    label.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
    note_->setText(label);
    note_->setVisible(!text.isEmpty());
    // The canvas alone: the scales and the layout do not depend on the note.
    if (auto* plotCanvas = qobject_cast<QwtPlotCanvas*>(canvas())) {
        plotCanvas->replot();
    }
}

QString TimePlot::canvasNote() const {
    return note_->text().text();
}

bool TimePlot::isCanvasNoteShown() const {
    return note_->isVisible() && !canvasNote().isEmpty();
}

void TimePlot::setTimeAxisTitleShown(bool shown) {
    QwtText title = axisTitle(QwtAxis::XBottom); // keeps its font
    title.setText(shown ? QStringLiteral("time [s]") : QString());
    setAxisTitle(QwtAxis::XBottom, title);
}

bool TimePlot::isTimeAxisTitleShown() const {
    return !axisTitle(QwtAxis::XBottom).isEmpty();
}

bool TimePlot::sameCurvesAs(const std::vector<TimeCurve>& curves) const {
    if (curves.size() != curves_.size()) {
        return false;
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const QwtPlotCurve& shown = *curves_[i];
        if (shown.title().text() != curves[i].title || shown.pen().color() != curves[i].color ||
            shown.pen().widthF() != curves[i].widthPx) {
            return false;
        }
    }
    return true;
}

bool TimePlot::sameDataAs(const std::vector<TimeCurve>& curves) const {
    for (std::size_t i = 0; i < curves.size(); ++i) {
        const SeriesView* shown = seriesViewOf(*curves_[i]);
        const SeriesView& next = curves[i].series;
        if (shown == nullptr || shown->keepAlive != next.keepAlive || shown->x != next.x ||
            shown->y != next.y || shown->count != next.count || shown->yStride != next.yStride ||
            seriesSummaryOf(*curves_[i]) != curves[i].summary.get()) {
            return false;
        }
    }
    return true;
}

void TimePlot::setCurves(std::vector<TimeCurve> curves) {
    if (sameCurvesAs(curves) && sameDataAs(curves)) {
        return; // nothing to redraw (the plots a q_omega move leaves as they were)
    }
    const bool hasData = std::any_of(curves.begin(), curves.end(),
                                     [](const TimeCurve& c) { return !c.series.empty(); });
    if (!curves.empty() && sameCurvesAs(curves)) {
        // The same curves over new data (a live frame, a re-filter): only the data change, and
        // the plot items and their legend entries stay.
        for (std::size_t i = 0; i < curves.size(); ++i) {
            curves_[i]->setData(seriesDataOf(curves[i])); // the curve owns its data
        }
    } else {
        replaceCurves(std::move(curves));
    }
    setHasData(hasData);
    if (isZoomed()) {
        replot();
    } else {
        fitToData();
    }
}

void TimePlot::replaceCurves(std::vector<TimeCurve> curves) {
    QHash<QString, bool> shownBefore;
    for (const QwtPlotCurve* curve : curves_) {
        shownBefore.insert(curve->title().text(), curve->isVisible());
    }
    clearEntries();
    curves_.clear();
    for (TimeCurve& spec : curves) {
        auto* curve = new TimeSeriesCurve(spec.title);
        curve->setPen(spec.color, spec.widthPx);
        curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
        curve->setData(seriesDataOf(spec)); // the curve owns its data
        addEntry(curve, {}, shownBefore.value(spec.title, spec.visible));
        curves_.push_back(curve);
    }
}

QwtPlotCurve* TimePlot::findCurve(const QString& title) const {
    const auto found = std::find_if(curves_.begin(), curves_.end(), [&](const QwtPlotCurve* c) {
        return c->title().text() == title;
    });
    return found == curves_.end() ? nullptr : *found;
}

const QwtPlotCurve* TimePlot::curve(const QString& title) const {
    return findCurve(title);
}

bool TimePlot::curveDrawnFromImage(const QString& title) const {
    const QwtPlotCurve* found = findCurve(title);
    return found != nullptr && static_cast<const TimeSeriesCurve*>(found)->lastDrawnFromImage();
}

void TimePlot::setCurveVisible(const QString& title, bool visible) {
    if (QwtPlotCurve* curve = findCurve(title)) {
        setEntryShown(curve, visible);
        replot();
    }
}

QStringList TimePlot::visibleCurveTitles() const {
    QStringList titles;
    for (const QwtPlotCurve* curve : curves_) {
        if (curve->isVisible()) {
            titles << curve->title().text();
        }
    }
    return titles;
}

QStringList TimePlot::curveTitles() const {
    QStringList titles;
    for (const QwtPlotCurve* curve : curves_) {
        titles << curve->title().text();
    }
    return titles;
}

TimeRange TimePlot::visibleTimeRange() const {
    const QwtScaleDiv& div = axisScaleDiv(QwtAxis::XBottom);
    return {std::min(div.lowerBound(), div.upperBound()),
            std::max(div.lowerBound(), div.upperBound())};
}

std::optional<TimeRange> TimePlot::dataTimeRange() const {
    std::optional<TimeRange> range;
    for (const QwtPlotCurve* curve : curves_) {
        const QRectF bounds = curve->data()->boundingRect();
        if (bounds.width() < 0.0) {
            continue;
        }
        range = range ? TimeRange{std::min(range->t0S, bounds.left()),
                                  std::max(range->t1S, bounds.right())}
                      : TimeRange{bounds.left(), bounds.right()};
    }
    return range;
}

void TimePlot::setTimeRange(double t0S, double t1S) {
    if (!(t0S < t1S) || !std::isfinite(t0S) || !std::isfinite(t1S)) {
        return;
    }
    settingTimeRange_ = true;
    setAxisScale(QwtAxis::XBottom, t0S, t1S);
    replot();
    settingTimeRange_ = false;
    const std::optional<TimeRange> whole = dataTimeRange();
    setZoomed(!whole || whole->t0S != t0S || whole->t1S != t1S);
}

void TimePlot::onTimeScaleChanged() {
    if (settingTimeRange_) {
        return;
    }
    const TimeRange range = visibleTimeRange();
    Q_EMIT timeRangeChanged(range.t0S, range.t1S);
}

void TimePlot::resizeEvent(QResizeEvent* event) {
    InteractivePlot::resizeEvent(event);
    // Qwt's default of 8 major steps overlaps the labels on a canvas of a few lines.
    const int lineHeightPx = axisWidget(QwtAxis::YLeft)->fontMetrics().height();
    const auto roomSteps =
        static_cast<int>(canvas()->height() / (kYTickSpacingLines * lineHeightPx));
    const int steps = std::clamp(roomSteps, kMinYSteps, kMaxYSteps);
    if (steps != axisMaxMajor(QwtAxis::YLeft)) {
        setAxisMaxMajor(QwtAxis::YLeft, steps);
        replot();
    }
    fitYAxisTitle();
}

void TimePlot::fitYAxisTitle() {
    const QString full = QStringLiteral("%1 [%2]").arg(yQuantity_, yUnit_);
    // The length Qwt draws the title in: the scale widget's, less its border distances.
    const QwtScaleWidget* scale = axisWidget(QwtAxis::YLeft);
    const int lengthPx = scale->height() - scale->startBorderDist() - scale->endBorderDist() -
                         2 * kAxisTitleMarginPx;
    QFont fitting = font();
    QString text = full;
    if (QFontMetrics(fitting).horizontalAdvance(full) > lengthPx) {
        // The unit alone, smaller down to a readable size; none where even that is cut (a
        // canvas a few lines high: the plot's own title names what it shows).
        text = yUnit_;
        const int widthPx = QFontMetrics(fitting).horizontalAdvance(text);
        if (widthPx > lengthPx) {
            fitting.setPointSizeF(std::max(kMinAxisTitlePt, fitting.pointSizeF() * lengthPx /
                                                                static_cast<double>(widthPx)));
        }
        if (QFontMetrics(fitting).horizontalAdvance(text) > lengthPx) {
            text.clear();
        }
    }
    QwtText title = axisTitle(QwtAxis::YLeft);
    if (title.text() != text || title.font() != fitting ||
        (title.renderFlags() & Qt::TextWordWrap) != 0) {
        title.setText(text);
        title.setFont(fitting);
        title.setRenderFlags(title.renderFlags() & ~Qt::TextWordWrap); // cut, never split
        setAxisTitle(QwtAxis::YLeft, title);
    }
}

QString TimePlot::readoutText(const QPointF& position) const {
    return readoutAtTime(position.x());
}

QString TimePlot::readoutAtTime(double timeS) const {
    QString text = QStringLiteral("t = %1 s").arg(timeS, 0, 'f', 3);
    for (const QwtPlotCurve* curve : curves_) {
        const SeriesView* view = seriesViewOf(*curve);
        if (!curve->isVisible() || view == nullptr || !view->spans(timeS)) {
            continue;
        }
        const qsizetype i = nearestSampleIndex(view->x, view->count, timeS);
        text += QStringLiteral("\n%1: %2 %3")
                    .arg(curve->title().text())
                    .arg(view->yAt(i), 0, 'g', 6)
                    .arg(yUnit_);
    }
    return text;
}

} // namespace vgyro::ui
