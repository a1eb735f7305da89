#include "ui/plots/bode_plot.hpp"

#include "ui/plots/plot_style.hpp"
#include "ui/plots/series_data.hpp"

#include <QHash>
#include <QPen>
#include <cmath>
#include <memory>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro::ui {

namespace {

constexpr double strongWidthPx = 2.0;
constexpr double faintWidthPx = 1.0;
constexpr int faintAlpha = 110;
constexpr double guideLevelDb = -3.0;
constexpr double magnitudeHeadroomDb = 1.0;
constexpr double phaseHeadroomDeg = 5.0;

void checkSpec(const BodeCurveSpec& spec) {
    if (spec.magnitudeDb.size() != spec.frequencyHz.size() ||
        spec.phaseDeg.size() != spec.frequencyHz.size()) {
        throw std::invalid_argument("Bode response '" + spec.title.toStdString() +
                                    "': " + std::to_string(spec.frequencyHz.size()) +
                                    " frequencies, " + std::to_string(spec.magnitudeDb.size()) +
                                    " magnitudes and " + std::to_string(spec.phaseDeg.size()) +
                                    " phases (expected equal lengths)");
    }
}

QwtPlotCurve* makeCurve(const BodeCurveSpec& spec, SeriesView view, Qt::PenStyle style) {
    auto* curve = new QwtPlotCurve(spec.title);
    const QColor color = spec.strong ? spec.color : PlotStyle::withAlpha(spec.color, faintAlpha);
    curve->setPen(QPen(color, spec.strong ? strongWidthPx : faintWidthPx, style));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setZ(spec.strong ? 30.0 : 20.0); // strong curves on top
    curve->setData(new SeriesData(std::move(view)));
    return curve;
}

} // namespace

BodePlot::BodePlot(QWidget* parent)
    : InteractivePlot(parent) {
    setAxisTitle(QwtAxis::XBottom, QStringLiteral("frequency [Hz]"));
    setAxisTitle(QwtAxis::YLeft, QStringLiteral("magnitude [dB] (solid)"));
    setAxisTitle(QwtAxis::YRight, QStringLiteral("phase [deg] (dashed)"));
    setAxisVisible(QwtAxis::YRight, true);
    // Headroom above 0 dB and 0 deg: a flat response at 0 dB would run along the frame.
    axisScaleEngine(QwtAxis::YLeft)->setMargins(0.0, magnitudeHeadroomDb);
    axisScaleEngine(QwtAxis::YRight)->setMargins(0.0, phaseHeadroomDeg);
    setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine());
    // The second zoomer's x axis: hidden, but logarithmic like the visible one.
    setAxisScaleEngine(QwtAxis::XTop, new QwtLogScaleEngine());
    addAxisZoomer(QwtAxis::XTop, QwtAxis::YRight);

    auto* guide = new QwtPlotMarker(QStringLiteral("-3 dB"));
    guide->setLineStyle(QwtPlotMarker::HLine);
    guide->setYValue(guideLevelDb);
    guide->setLinePen(PlotStyle::guideColor(), 0.0, Qt::DashDotLine);
    QwtText guideLabel(QStringLiteral("-3 dB"));
    guideLabel.setColor(PlotStyle::guideColor());
    guide->setLabel(guideLabel);
    guide->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    guide->setItemAttribute(QwtPlotItem::AutoScale, false);
    guide->attach(this); // owned by the plot

    setEmptyText(QStringLiteral("no frequency response"));
    setHasData(false);
}

void BodePlot::setResponses(std::vector<BodeCurveSpec> responses) {
    for (const BodeCurveSpec& spec : responses) {
        checkSpec(spec);
    }
    QHash<QString, bool> shownBefore;
    for (const QwtPlotCurve* curve : magnitudeCurves_) {
        shownBefore.insert(curve->title().text(), curve->isVisible());
    }
    clearEntries();
    magnitudeCurves_.clear();
    phaseCurves_.clear();
    bool hasData = false;
    for (BodeCurveSpec& spec : responses) {
        hasData = hasData || !spec.frequencyHz.empty();
        // The curves read the spec's vectors in place; the spec lives as long as they do.
        const auto owned = std::make_shared<const BodeCurveSpec>(std::move(spec));
        const auto count = static_cast<qsizetype>(owned->frequencyHz.size());
        auto* magnitude =
            makeCurve(*owned, {owned, owned->frequencyHz.data(), owned->magnitudeDb.data(), count},
                      Qt::SolidLine);
        auto* phase =
            makeCurve(*owned, {owned, owned->frequencyHz.data(), owned->phaseDeg.data(), count},
                      Qt::DashLine);
        phase->setYAxis(QwtAxis::YRight);
        addEntry(magnitude, {phase}, shownBefore.value(owned->title, true));
        magnitudeCurves_.push_back(magnitude);
        phaseCurves_.push_back(phase);
    }
    setHasData(hasData);
    if (isZoomed()) {
        replot();
    } else {
        fitToData();
    }
}

void BodePlot::setBandwidthMarkers(const std::vector<BandwidthMarker>& markers) {
    for (const BandwidthMarker& marker : markers) {
        if (!(marker.frequencyHz > 0.0) || !std::isfinite(marker.frequencyHz)) {
            throw std::invalid_argument("bandwidth marker '" + marker.label.toStdString() +
                                        "': frequency " + std::to_string(marker.frequencyHz) +
                                        " Hz cannot be shown on a log axis (expected > 0)");
        }
    }
    for (QwtPlotMarker* marker : markers_) {
        marker->detach();
        delete marker;
    }
    markers_.clear();
    for (const BandwidthMarker& spec : markers) {
        auto* marker = new QwtPlotMarker(spec.label);
        marker->setLineStyle(QwtPlotMarker::VLine);
        marker->setXValue(spec.frequencyHz);
        marker->setLinePen(spec.color, 1.0, Qt::DotLine);
        QwtText label(spec.label);
        label.setColor(spec.color);
        label.setBackgroundBrush(PlotStyle::withAlpha(PlotStyle::canvasBackground(), 200));
        marker->setLabel(label);
        // Vertical text along the line: markers a little apart do not overprint each other.
        marker->setLabelOrientation(Qt::Vertical);
        marker->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
        marker->setZ(40.0);
        marker->attach(this);
        markers_.push_back(marker);
    }
    replot();
}

const QwtPlotCurve* BodePlot::magnitudeCurve(int index) const {
    return magnitudeCurves_.at(static_cast<std::size_t>(index));
}

const QwtPlotCurve* BodePlot::phaseCurve(int index) const {
    return phaseCurves_.at(static_cast<std::size_t>(index));
}

std::vector<const QwtPlotMarker*> BodePlot::bandwidthMarkers() const {
    return {markers_.begin(), markers_.end()};
}

QString BodePlot::readoutText(const QPointF& position) const {
    return readoutAtFrequency(position.x());
}

QString BodePlot::readoutAtFrequency(double frequencyHz) const {
    QString text = QStringLiteral("f = %1 Hz").arg(frequencyHz, 0, 'g', 4);
    for (std::size_t c = 0; c < magnitudeCurves_.size(); ++c) {
        const QwtPlotCurve* magnitude = magnitudeCurves_[c];
        const SeriesView* magnitudeView = seriesViewOf(*magnitude);
        const SeriesView* phaseView = seriesViewOf(*phaseCurves_[c]);
        if (!magnitude->isVisible() || magnitudeView == nullptr || phaseView == nullptr ||
            !magnitudeView->spans(frequencyHz)) {
            continue;
        }
        const qsizetype i = nearestSampleIndex(magnitudeView->x, magnitudeView->count, frequencyHz);
        text += QStringLiteral("\n%1: %2 dB, %3 deg")
                    .arg(magnitude->title().text())
                    .arg(magnitudeView->yAt(i), 0, 'f', 2)
                    .arg(phaseView->yAt(i), 0, 'f', 1);
    }
    return text;
}

} // namespace vgyro::ui
