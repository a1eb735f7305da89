#include "ui/plots/tuning_plot.hpp"

#include "ui/plots/plot_style.hpp"

#include <QMouseEvent>
#include <QPen>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro::ui {

namespace {

constexpr double curveWidthPx = 2.0;
constexpr int bestSymbolPx = 11;
constexpr int clickSlopPx = 3; // a press and release this close is a click, not a zoom drag
constexpr int labelBackgroundAlpha = 200;

void checkSpec(const TuningCurveSpec& spec) {
    if (spec.values.size() != spec.qOmegaDegH.size()) {
        throw std::invalid_argument("tuning curve: " + std::to_string(spec.qOmegaDegH.size()) +
                                    " q_omega values and " + std::to_string(spec.values.size()) +
                                    " figures (expected equal lengths)");
    }
    const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!std::all_of(spec.qOmegaDegH.begin(), spec.qOmegaDegH.end(), positive)) {
        throw std::invalid_argument("tuning curve: every q_omega must be > 0 (a log axis)");
    }
    if (spec.logValues && (!std::all_of(spec.values.begin(), spec.values.end(), positive) ||
                           (spec.flatValue && !positive(*spec.flatValue)))) {
        throw std::invalid_argument("tuning curve: errors on a log axis must be > 0");
    }
}

QwtText labelText(const QString& text, const QColor& color) {
    QwtText label(text);
    label.setColor(color);
    label.setBackgroundBrush(
        PlotStyle::withAlpha(PlotStyle::canvasBackground(), labelBackgroundAlpha));
    return label;
}

} // namespace

TuningPlot::TuningPlot(QWidget* parent)
    : InteractivePlot(parent)
    , best_(new QwtPlotMarker(QStringLiteral("best q_omega")))
    , current_(new QwtPlotMarker(QStringLiteral("current q_omega"))) {
    setAxisTitle(QwtAxis::XBottom, QStringLiteral("q_omega [deg/h]"));
    setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine());

    const QColor direct = PlotStyle::roleColor(SeriesRole::Direct);
    best_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(direct), QPen(Qt::black, 1.0),
                                   QSize(bestSymbolPx, bestSymbolPx)));
    // Below the point: the curve has its minimum there, so nothing else is below it.
    best_->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    best_->setItemAttribute(QwtPlotItem::AutoScale, false);
    best_->setZ(50.0);
    current_->setLineStyle(QwtPlotMarker::VLine);
    current_->setLinePen(PlotStyle::guideColor(), 1.5, Qt::DashLine);
    current_->setLabel(labelText(QStringLiteral("current q_omega"), PlotStyle::guideColor()));
    current_->setLabelOrientation(Qt::Vertical);
    current_->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    current_->setItemAttribute(QwtPlotItem::AutoScale, false);
    current_->setZ(40.0);
    current_->setXValue(1e4);
    clear();
}

void TuningPlot::setCurve(TuningCurveSpec spec) {
    checkSpec(spec);
    clearEntries();
    spec_ = std::move(spec);
    if (spec_.logValues) {
        setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine());
    } else {
        setAxisScaleEngine(QwtAxis::YLeft, new QwtLinearScaleEngine());
    }
    setAxisTitle(QwtAxis::YLeft, spec_.valueTitle);

    direct_ = new QwtPlotCurve(QStringLiteral("direct model"));
    direct_->setPen(QPen(PlotStyle::roleColor(SeriesRole::Direct), curveWidthPx));
    direct_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    direct_->setZ(30.0); // above the flat line it meets at large q_omega
    direct_->setSymbol(new QwtSymbol(
        QwtSymbol::Ellipse, QBrush(PlotStyle::roleColor(SeriesRole::Direct)), QPen(), QSize(4, 4)));
    direct_->setSamples(QVector<double>(spec_.qOmegaDegH.begin(), spec_.qOmegaDegH.end()),
                        QVector<double>(spec_.values.begin(), spec_.values.end()));
    addEntry(direct_, {}, true);
    flat_ = nullptr;
    if (spec_.flatValue && !spec_.qOmegaDegH.empty()) {
        flat_ = new QwtPlotCurve(QStringLiteral("differencing model (no q_omega)"));
        flat_->setPen(
            QPen(PlotStyle::roleColor(SeriesRole::Differencing), curveWidthPx, Qt::DashLine));
        flat_->setSamples(QVector<double>{spec_.qOmegaDegH.front(), spec_.qOmegaDegH.back()},
                          QVector<double>{*spec_.flatValue, *spec_.flatValue});
        addEntry(flat_, {}, true);
    }
    best_->setValue(spec_.bestQOmegaDegH, spec_.bestValue);
    best_->setLabel(labelText(QStringLiteral("best %1 deg/h: %2")
                                  .arg(spec_.bestQOmegaDegH, 0, 'g', 4)
                                  .arg(valueText(spec_.bestValue)),
                              PlotStyle::roleColor(SeriesRole::Direct)));
    best_->attach(this);
    current_->attach(this);
    setHasData(true);
    fitToData();
}

TuningPlot::~TuningPlot() {
    for (QwtPlotMarker* marker : {best_, current_}) {
        if (marker->plot() == nullptr) {
            delete marker; // attached ones go with the plot
        }
    }
}

void TuningPlot::clear() {
    clearEntries();
    direct_ = nullptr;
    flat_ = nullptr;
    best_->detach();
    current_->detach();
    spec_ = {};
    setHasData(false);
    replot();
}

void TuningPlot::setCurrentQOmega(double qOmegaDegH) {
    current_->setXValue(qOmegaDegH);
    replot();
}

int TuningPlot::pixelOfQOmega(double qOmegaDegH) const {
    return static_cast<int>(std::lround(canvasMap(QwtAxis::XBottom).transform(qOmegaDegH)));
}

double TuningPlot::qOmegaAtPixel(int pixelX) const {
    return canvasMap(QwtAxis::XBottom).invTransform(pixelX);
}

QString TuningPlot::valueText(double value) const {
    return spec_.logValues ? QStringLiteral("%1 deg/s").arg(value, 0, 'g', 4)
                           : QStringLiteral("%1").arg(value, 0, 'g', 7);
}

QString TuningPlot::readoutText(const QPointF& position) const {
    QString text = QStringLiteral("q_omega = %1 deg/h").arg(position.x(), 0, 'g', 4);
    const std::vector<double>& q = spec_.qOmegaDegH;
    if (q.empty()) {
        return text;
    }
    // The nearest point in log10 q_omega, as the axis shows them.
    const auto above = std::lower_bound(q.begin(), q.end(), position.x());
    auto nearest = above == q.end() ? std::prev(above) : above;
    if (above != q.begin() && above != q.end() &&
        std::abs(std::log10(position.x() / *std::prev(above))) <
            std::abs(std::log10(*above / position.x()))) {
        nearest = std::prev(above);
    }
    const auto i = static_cast<std::size_t>(std::distance(q.begin(), nearest));
    return text + QStringLiteral("\ndirect model at %1 deg/h: %2")
                      .arg(q[i], 0, 'g', 4)
                      .arg(valueText(spec_.values[i]));
}

bool TuningPlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == canvas() && (event->type() == QEvent::MouseButtonPress ||
                                event->type() == QEvent::MouseButtonRelease)) {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        const QPoint at = mouse->position().toPoint();
        if (mouse->button() == Qt::LeftButton && event->type() == QEvent::MouseButtonPress) {
            pressedAt_ = at;
        } else if (mouse->button() == Qt::LeftButton && pressedAt_) {
            const bool click = (at - *pressedAt_).manhattanLength() <= clickSlopPx;
            pressedAt_.reset();
            if (click && hasCurve()) {
                emit qOmegaClicked(qOmegaAtPixel(at.x()));
            }
        }
    }
    return InteractivePlot::eventFilter(watched, event);
}

} // namespace vgyro::ui
