#include "ui/plots/interactive_plot.hpp"

#include "ui/plots/plot_style.hpp"
#include "ui/plots/series_data.hpp"

#include <QColor>
#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPen>
#include <QSignalBlocker>
#include <QStack>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <optional>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <utility>

namespace vgyro::ui {

namespace {

// One wheel notch (120 units) narrows the x range to this fraction, around the cursor.
constexpr double wheelZoomPerNotch = 0.8;
constexpr double wheelUnitsPerNotch = 120.0;
constexpr int readoutBackgroundAlpha = 225;
// Between the readout's text and its border [px].
constexpr int kReadoutPaddingPx = 4;
// Two x ranges this close (relative to their width) are the same zoom step.
constexpr double sameRangeTolerance = 1e-9;

bool sameXRange(const QRectF& a, const QRectF& b) {
    const double tolerance =
        sameRangeTolerance * std::max(std::abs(a.width()), std::abs(b.width()));
    return std::abs(a.left() - b.left()) <= tolerance &&
           std::abs(a.right() - b.right()) <= tolerance;
}

// Qwt's default buttons: right click zooms to the first step, middle click one step back.
// vgyro's: right click one step back, Ctrl + right click the first step, Shift + right click
// one step forward (the middle button pans).
void setZoomButtons(QwtPlotZoomer& zoomer) {
    zoomer.setMousePattern(QwtEventPattern::MouseSelect2, Qt::RightButton, Qt::ControlModifier);
    zoomer.setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton);
    zoomer.setMousePattern(QwtEventPattern::MouseSelect6, Qt::RightButton, Qt::ShiftModifier);
}

// The axes' rectangle of a zoomer, as it stores its steps.
QRectF scaleRectOf(const QwtPlotZoomer& zoomer) {
    const QwtPlot& plot = *zoomer.plot();
    const QwtScaleDiv& x = plot.axisScaleDiv(zoomer.xAxis());
    const QwtScaleDiv& y = plot.axisScaleDiv(zoomer.yAxis());
    return QRectF(x.lowerBound(), y.lowerBound(), x.range(), y.range()).normalized();
}

// The lowest and highest finite y of a curve's samples with x in x0..x1 (an ascending x);
// from the min/max envelope when the span holds many samples.
std::optional<std::pair<double, double>> yRangeOver(const QwtPlotCurve& curve, double x0,
                                                    double x1) {
    const SeriesView* view = seriesViewOf(curve);
    if (view == nullptr || view->empty()) {
        return std::nullopt;
    }
    std::optional<std::pair<double, double>> range;
    const auto take = [&range](double x, double y, double from, double to) {
        if (x >= from && x <= to && std::isfinite(y)) {
            range = range ? std::pair{std::min(range->first, y), std::max(range->second, y)}
                          : std::pair{y, y};
        }
    };
    const std::ptrdiff_t first = lowerBoundIndex(view->x, view->count, x0);
    const std::ptrdiff_t last = upperBoundIndex(view->x, view->count, x1);
    const SeriesSummary* summary = seriesSummaryOf(curve);
    constexpr std::ptrdiff_t scanLimit = 64 * SeriesSummary::kEnvelopeBin;
    if (summary != nullptr && summary->envelopeCovers(view->count) && last - first > scanLimit) {
        if (first == 0 && last == view->count) {
            // Every sample: the envelope's extremes are the bounds' (the same bits).
            const SeriesBounds& bounds = summary->bounds;
            return bounds.empty ? std::nullopt : std::optional{std::pair{bounds.minY, bounds.maxY}};
        }
        summary->forEachEnvelopeSample(*view, first, last, [&](std::ptrdiff_t i) {
            take(view->xAt(i), view->yAt(i), x0, x1);
        });
        return range;
    }
    for (std::ptrdiff_t i = first; i < last; ++i) {
        take(view->xAt(i), view->yAt(i), x0, x1);
    }
    return range;
}

// A legend that can be made wider than its entries (setMinimumWidth), so that plots stacked in
// a column can give their legends one width: QwtPlotLayout sizes a legend by its size hint.
class WidenableLegend final : public QwtLegend {
public:
    using QwtLegend::QwtLegend;

    QSize sizeHint() const override {
        const QSize hint = QwtLegend::sizeHint();
        return {std::max(hint.width(), minimumWidth()), hint.height()};
    }
};

} // namespace

// A zoomer whose tracker shows the plot's readout text.
class InteractivePlot::ReadoutZoomer final : public QwtPlotZoomer {
public:
    ReadoutZoomer(InteractivePlot& plot, QWidget* canvas)
        : QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, canvas, false)
        , plot_(plot) {
        setTrackerMode(AlwaysOn);
        setZoomButtons(*this);
    }

    // The text's box: as large as the text in the tracker font plus a padding on every
    // side, inside the canvas. Qwt's box is exactly the text's bounding size, and its border
    // drawn over the last glyphs clipped the readout ("deg/").
    QRect trackerRect(const QFont& font) const override {
        QRect box = QwtPlotZoomer::trackerRect(font);
        if (box.isEmpty()) {
            return box;
        }
        box.adjust(0, 0, 2 * kReadoutPaddingPx, 2 * kReadoutPaddingPx);
        const QRect area = pickArea().boundingRect().toRect();
        box.moveRight(std::min(box.right(), area.right()));
        box.moveBottom(std::min(box.bottom(), area.bottom()));
        box.moveLeft(std::max(box.left(), area.left()));
        box.moveTop(std::max(box.top(), area.top()));
        return box;
    }

    void drawTracker(QPainter* painter) const override {
        const QRect box = trackerRect(trackerFont());
        if (box.isEmpty()) {
            return;
        }
        painter->setPen(QPen(PlotStyle::guideColor()));
        painter->setBrush(
            PlotStyle::withAlpha(PlotStyle::canvasBackground(), readoutBackgroundAlpha));
        painter->drawRect(box.adjusted(0, 0, -1, -1));
        trackerText(trackerPosition())
            .draw(painter, box.adjusted(kReadoutPaddingPx, kReadoutPaddingPx, -kReadoutPaddingPx,
                                        -kReadoutPaddingPx));
    }

protected:
    QwtText trackerTextF(const QPointF& position) const override {
        QwtText text(plot_.readoutText(position));
        text.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
        text.setFont(trackerFont()); // measured and drawn in the same font
        return text;
    }

    void rescale() override {
        const bool before = std::exchange(plot_.zoomerRescaling_, true);
        QwtPlotZoomer::rescale();
        plot_.zoomerRescaling_ = before;
    }

private:
    InteractivePlot& plot_;
};

InteractivePlot::InteractivePlot(QWidget* parent)
    : QwtPlot(parent) {
    grid_ = PlotStyle::apply(*this);
    // Qwt asks for room for every legend entry: with many gyros that alone would make the
    // window taller than a laptop screen. The legend scrolls instead.
    setMinimumSize(kMinimumSize);
    scalePalette_ = axisWidget(QwtAxis::XBottom)->palette();
    // A replot schedules one repaint instead of painting at once: new data, the axes that
    // follow it and linked plots replot several times per frame, and paint once.
    if (auto* plotCanvas = qobject_cast<QwtPlotCanvas*>(canvas())) {
        plotCanvas->setPaintAttribute(QwtPlotCanvas::ImmediatePaint, false);
    }

    legend_ = new WidenableLegend();
    legend_->setDefaultItemMode(QwtLegendData::Checkable);
    insertLegend(legend_, QwtPlot::RightLegend); // the plot owns the legend
    connect(legend_, &QwtLegend::checked, this,
            [this](const QVariant& itemInfo, bool on, int) { onLegendChecked(itemInfo, on); });

    auto* zoomer = new ReadoutZoomer(*this, canvas());
    connect(zoomer, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) { onZoomed(); });
    zoomers_.push_back(zoomer);

    panner_ = new QwtPlotPanner(canvas());
    panner_->setMouseButton(Qt::MiddleButton);
    connect(panner_, &QwtPlotPanner::panned, this, [this](int, int) {
        zoomed_ = true;
        yChosen_ = true;
    });
    connect(axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
            &InteractivePlot::onXScaleChanged);

    emptyLabel_ = new QwtPlotTextLabel();
    emptyLabel_->setZ(1000.0); // above every curve and band
    emptyLabel_->setVisible(false);
    emptyLabel_->attach(this);
    setEmptyText(QStringLiteral("no data"));

    // Installed after the zoomer, so this filter sees the canvas events first.
    canvas()->installEventFilter(this);
}

InteractivePlot::~InteractivePlot() {
    // The canvas outlives this part of the object (QWidget deletes it later) and still gets
    // events; they must not reach a half-destroyed plot.
    canvas()->removeEventFilter(this);
}

void InteractivePlot::setEmptyText(const QString& text) {
    QwtText label(text);
    QFont font = label.font();
    font.setPointSizeF(font.pointSizeF() * 1.3);
    label.setFont(font);
    label.setColor(PlotStyle::guideColor());
    label.setRenderFlags(Qt::AlignCenter);
    emptyLabel_->setText(label);
}

QString InteractivePlot::emptyText() const {
    return emptyLabel_->text().text();
}

bool InteractivePlot::isShowingEmptyText() const {
    return emptyLabel_->isVisible();
}

void InteractivePlot::resetZoom() {
    fitToData();
    Q_EMIT zoomReset();
}

void InteractivePlot::fitToData() {
    const bool before = std::exchange(fitting_, true);
    for (const QwtAxisId axis :
         {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::XTop, QwtAxis::YRight}) {
        setAxisAutoScale(axis, true);
    }
    yChosen_ = false;
    replot();
    for (QwtPlotZoomer* zoomer : zoomers_) {
        zoomer->setZoomBase(false); // the stack restarts at the whole data
    }
    fitting_ = before;
    zoomed_ = false;
}

void InteractivePlot::replot() {
    if (yFollowsX_ && !yChosen_ && !axisAutoScale(QwtAxis::XBottom)) {
        fitYToVisibleX();
    }
    QwtPlot::replot();
}

void InteractivePlot::fitYToVisibleX() {
    updateAxes(); // the x scale just set
    const QwtScaleDiv& x = axisScaleDiv(QwtAxis::XBottom);
    const double x0 = std::min(x.lowerBound(), x.upperBound());
    const double x1 = std::max(x.lowerBound(), x.upperBound());
    for (const QwtAxisId axis : {QwtAxis::YLeft, QwtAxis::YRight}) {
        std::optional<std::pair<double, double>> range;
        for (const QwtPlotItem* item : itemList(QwtPlotItem::Rtti_PlotCurve)) {
            const auto* curve = static_cast<const QwtPlotCurve*>(item);
            if (!curve->isVisible() || curve->yAxis() != axis ||
                curve->xAxis() != QwtAxis::XBottom) {
                continue;
            }
            if (const auto r = yRangeOver(*curve, x0, x1)) {
                range = range ? std::pair{std::min(range->first, r->first),
                                          std::max(range->second, r->second)}
                              : *r;
            }
        }
        if (!range) {
            setAxisAutoScale(axis, true);
            continue;
        }
        // As the autoscale would divide it, over the visible samples only.
        double low = range->first;
        double high = range->second;
        double step = 0.0;
        QwtScaleEngine* engine = axisScaleEngine(axis);
        engine->autoScale(axisMaxMajor(axis), low, high, step);
        setAxisScaleDiv(
            axis, engine->divideScale(low, high, axisMaxMajor(axis), axisMaxMinor(axis), step));
    }
}

void InteractivePlot::onXScaleChanged() {
    if (zoomerRescaling_ || fitting_) {
        return; // the rubber band's own step, or the restart of the steps
    }
    // Blocked: the zoomer's own signal would take the mirrored step for a user's step.
    for (QwtPlotZoomer* zoomer : zoomers_) {
        const QSignalBlocker block(zoomer);
        const QRectF now = scaleRectOf(*zoomer);
        QStack<QRectF> stack = zoomer->zoomStack();
        const auto index = static_cast<qsizetype>(zoomer->zoomRectIndex());
        if (!hasData_) {
            stack.clear();
            stack.push(now); // nothing to step back to yet
            zoomer->setZoomStack(stack, 0);
        } else if (index > 0 && sameXRange(stack[index - 1], now)) {
            zoomer->setZoomStack(stack, static_cast<int>(index - 1)); // a linked step back
        } else if (!sameXRange(stack[index], now)) {
            stack.resize(index + 1);
            stack.push(now);
            zoomer->setZoomStack(stack, static_cast<int>(stack.size() - 1));
        }
    }
}

void InteractivePlot::addEntry(QwtPlotItem* main, const std::vector<QwtPlotItem*>& companions,
                               bool shown) {
    main->setItemAttribute(QwtPlotItem::Legend, true);
    main->attach(this); // creates the legend label (QwtLegend updates synchronously)
    for (QwtPlotItem* companion : companions) {
        companion->setItemAttribute(QwtPlotItem::Legend, false);
        companion->attach(this);
    }
    entries_.push_back({main, companions});
    setEntryShown(main, shown);
}

void InteractivePlot::clearEntries() {
    for (const Entry& entry : entries_) {
        for (QwtPlotItem* companion : entry.companions) {
            companion->detach();
            delete companion;
        }
        entry.main->detach();
        delete entry.main;
    }
    entries_.clear();
}

const InteractivePlot::Entry* InteractivePlot::findEntry(const QwtPlotItem* main) const {
    const auto found = std::find_if(entries_.begin(), entries_.end(),
                                    [main](const Entry& entry) { return entry.main == main; });
    return found == entries_.end() ? nullptr : &*found;
}

void InteractivePlot::setEntryShown(QwtPlotItem* main, bool shown) {
    const Entry* entry = findEntry(main);
    if (entry == nullptr) {
        return;
    }
    main->setVisible(shown);
    for (QwtPlotItem* companion : entry->companions) {
        companion->setVisible(shown);
    }
    refreshLegendCheck(main, shown);
    entryShownChanged(main, shown);
}

void InteractivePlot::entryShownChanged(QwtPlotItem*, bool) {}

void InteractivePlot::refreshLegendCheck(QwtPlotItem* main, bool shown) {
    if (auto* label = qobject_cast<QwtLegendLabel*>(legend_->legendWidget(itemToInfo(main)))) {
        label->setChecked(shown);
        // A hidden curve's entry greyed and struck out: a sunken frame alone reads as shown.
        QFont font = label->font();
        font.setStrikeOut(!shown);
        label->setFont(font);
        QPalette palette = label->palette();
        const QColor text = shown ? legend_->palette().color(QPalette::Text)
                                  : legend_->palette().color(QPalette::Disabled, QPalette::Text);
        palette.setColor(QPalette::Text, text);
        palette.setColor(QPalette::WindowText, text);
        label->setPalette(palette);
    }
}

void InteractivePlot::onLegendChecked(const QVariant& itemInfo, bool on) {
    if (QwtPlotItem* item = infoToItem(itemInfo)) {
        setEntryShown(item, on);
        replot();
    }
}

void InteractivePlot::addAxisZoomer(QwtAxisId xAxis, QwtAxisId yAxis) {
    auto* zoomer = new QwtPlotZoomer(xAxis, yAxis, canvas(), false);
    zoomer->setTrackerMode(QwtPicker::AlwaysOff);
    setZoomButtons(*zoomer);
    zoomer->setRubberBand(QwtPicker::NoRubberBand); // the first zoomer draws it
    zoomers_.push_back(zoomer);
    // Stay the first filter on the canvas, ahead of the new zoomer.
    canvas()->removeEventFilter(this);
    canvas()->installEventFilter(this);
}

void InteractivePlot::setHasData(bool hasData) {
    hasData_ = hasData;
    emptyLabel_->setVisible(!hasData);
    grid_->setVisible(hasData);
    // Numbers of nothing (Qwt's default 0..1000) would mislead: scales are drawn transparent,
    // their titles keep an explicit colour. Only colours change, not the layout: a layout
    // change of a plot that was never shown leaves its exports with scales that do not line
    // up with the curves.
    for (const QwtAxisId axis :
         {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::XTop, QwtAxis::YRight}) {
        QwtScaleWidget* scale = axisWidget(axis);
        QwtText title = scale->title();
        title.setColor(scalePalette_.color(QPalette::WindowText));
        scale->setTitle(title);
        QPalette palette = scalePalette_;
        if (!hasData) {
            palette.setColor(QPalette::Text, Qt::transparent);
            palette.setColor(QPalette::WindowText, Qt::transparent);
        }
        scale->setPalette(palette);
    }
}

void InteractivePlot::onZoomed() {
    if (zoomers_.front()->zoomRectIndex() == 0) {
        resetZoom(); // back at the first step: the whole (possibly new) data
    } else {
        zoomed_ = true;
        yChosen_ = true; // a zoom step holds a y range too
    }
}

void InteractivePlot::zoomXAroundPixel(double pixelX, double factor) {
    const QwtScaleMap map = canvasMap(QwtAxis::XBottom);
    const double left = pixelX - (pixelX - map.p1()) * factor;
    const double right = pixelX + (map.p2() - pixelX) * factor;
    setAxisScale(QwtAxis::XBottom, map.invTransform(left), map.invTransform(right));
    replot();
    zoomed_ = true;
}

bool InteractivePlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched != canvas()) {
        return QwtPlot::eventFilter(watched, event);
    }
    if (event->type() == QEvent::Wheel) {
        const auto* wheel = static_cast<QWheelEvent*>(event);
        const double notches = wheel->angleDelta().y() / wheelUnitsPerNotch;
        if (notches != 0.0) {
            zoomXAroundPixel(wheel->position().x(), std::pow(wheelZoomPerNotch, notches));
        }
        return true;
    }
    if (event->type() == QEvent::MouseButtonRelease) {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        // The zoomer alone would do nothing at its first step, even after a pan or a wheel
        // zoom; the whole data is what the user asks for then.
        const bool toWholeData = mouse->modifiers().testFlag(Qt::ControlModifier) ||
                                 zoomers_.front()->zoomRectIndex() == 0;
        if (mouse->button() == Qt::RightButton && toWholeData) {
            resetZoom();
            return true;
        }
    }
    return QwtPlot::eventFilter(watched, event);
}

} // namespace vgyro::ui
