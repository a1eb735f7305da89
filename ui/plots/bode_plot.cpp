#include "ui/plots/bode_plot.hpp"

#include "ui/plots/canvas_aligner.hpp"
#include "ui/plots/last_clicked_plot.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/series_data.hpp"

#include <QHash>
#include <QPen>
#include <QVBoxLayout>
#include <cmath>
#include <functional>
#include <memory>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro::ui {

namespace {

constexpr double strongWidthPx = 2.0;
constexpr double faintWidthPx = 1.0;
constexpr int faintAlpha = 110;
constexpr int markerLabelAlpha = 200;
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

QwtPlotCurve* makeCurve(const BodeCurveSpec& spec, SeriesView view) {
    auto* curve = new QwtPlotCurve(spec.title);
    const QColor color = spec.strong ? spec.color : PlotStyle::withAlpha(spec.color, faintAlpha);
    curve->setPen(QPen(color, spec.strong ? strongWidthPx : faintWidthPx));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setZ(spec.strong ? 30.0 : 20.0); // strong curves on top
    curve->setData(new SeriesData(std::move(view)));
    return curve;
}

QwtPlotMarker* makeBandwidthMarker(const BandwidthMarker& spec, bool labelled) {
    auto* marker = new QwtPlotMarker(spec.label);
    marker->setLineStyle(QwtPlotMarker::VLine);
    marker->setXValue(spec.frequencyHz);
    marker->setLinePen(spec.color, 1.0, Qt::DotLine);
    marker->setZ(40.0);
    if (labelled) {
        QwtText label(spec.label);
        label.setColor(spec.color);
        label.setBackgroundBrush(
            PlotStyle::withAlpha(PlotStyle::canvasBackground(), markerLabelAlpha));
        marker->setLabel(label);
        // Vertical text along the line: markers a little apart do not overprint each other.
        marker->setLabelOrientation(Qt::Vertical);
        marker->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    }
    return marker;
}

} // namespace

// One of the two plots: a log frequency axis and one linear y axis; the readout is the
// Bode plot's (both quantities at the cursor's frequency).
class BodeAxisPlot final : public InteractivePlot {
public:
    BodeAxisPlot(const BodePlot& owner, const QString& yTitle, double headroom)
        : owner_(owner) {
        setAxisTitle(QwtAxis::XBottom, QStringLiteral("frequency [Hz]"));
        setAxisTitle(QwtAxis::YLeft, yTitle);
        // Headroom above 0 dB and 0 deg: a flat response at 0 would run along the frame.
        axisScaleEngine(QwtAxis::YLeft)->setMargins(0.0, headroom);
        setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine());
        setYFollowsVisibleX(true);
        setHasData(false);
    }

    QString readoutText(const QPointF& position) const override {
        return owner_.readoutAtFrequency(position.x());
    }

    void replaceCurves(const std::vector<std::pair<QwtPlotCurve*, bool>>& curves) {
        clearEntries();
        bool hasData = false;
        for (const auto& [curve, shown] : curves) {
            addEntry(curve, {}, shown);
            hasData = hasData || curve->dataSize() > 0;
        }
        setHasData(hasData);
        if (isZoomed()) {
            replot();
        } else {
            fitToData();
        }
    }

    void showEntry(QwtPlotItem* curve, bool shown) {
        if (curve->isVisible() != shown) {
            setEntryShown(curve, shown);
            replot();
        }
    }

    void fitWithoutSignal() { fitToData(); }
    void markZoomed() { setZoomed(true); }

    std::function<void(const QwtPlotItem*, bool)> onEntryShown;

protected:
    void entryShownChanged(QwtPlotItem* main, bool shown) override {
        if (onEntryShown) {
            onEntryShown(main, shown);
        }
    }

private:
    const BodePlot& owner_;
};

BodePlot::BodePlot(QWidget* parent)
    : QWidget(parent)
    , magnitude_(new BodeAxisPlot(*this, QStringLiteral("magnitude [dB]"), magnitudeHeadroomDb))
    , phase_(new BodeAxisPlot(*this, QStringLiteral("phase [deg]"), phaseHeadroomDeg))
    , aligner_(new CanvasAligner(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(magnitude_, 1);
    layout->addWidget(phase_, 1);
    aligner_->addPlot(magnitude_);
    aligner_->addPlot(phase_);
    clicked_ = new LastClickedPlot({magnitude_, phase_}, magnitude_, this);

    auto* guide = new QwtPlotMarker(QStringLiteral("-3 dB"));
    guide->setLineStyle(QwtPlotMarker::HLine);
    guide->setYValue(guideLevelDb);
    guide->setLinePen(PlotStyle::guideColor(), 0.0, Qt::DashDotLine);
    QwtText guideLabel(QStringLiteral("-3 dB"));
    guideLabel.setColor(PlotStyle::guideColor());
    guide->setLabel(guideLabel);
    guide->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    guide->setItemAttribute(QwtPlotItem::AutoScale, false);
    guide->attach(magnitude_); // owned by the plot

    for (const auto& pair : {std::pair{magnitude_, phase_}, std::pair{phase_, magnitude_}}) {
        // Named copies, not structured bindings: lambdas capture those from C++20, clang 14
        // (the sanitizer build's compiler) not yet.
        BodeAxisPlot* from = pair.first;
        BodeAxisPlot* to = pair.second;
        connect(from->axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this,
                [this, from, to] { followFrequency(*from, *to); });
        connect(from, &InteractivePlot::zoomReset, this, [this, to] {
            if (!syncing_) {
                syncing_ = true;
                to->fitWithoutSignal();
                syncing_ = false;
            }
        });
        from->onEntryShown = [this, from](const QwtPlotItem* curve, bool shown) {
            followVisibility(*from, curve, shown);
        };
    }
    setEmptyText(QStringLiteral("no frequency response"));
}

void BodePlot::followFrequency(BodeAxisPlot& from, BodeAxisPlot& to) {
    if (syncing_ || from.axisAutoScale(QwtAxis::XBottom)) {
        return; // the other plot's own move, or a fit to the data (both fit together)
    }
    syncing_ = true;
    const QwtScaleDiv& div = from.axisScaleDiv(QwtAxis::XBottom);
    to.setAxisScale(QwtAxis::XBottom, div.lowerBound(), div.upperBound());
    to.replot();
    to.markZoomed();
    syncing_ = false;
}

void BodePlot::followVisibility(const BodeAxisPlot& from, const QwtPlotItem* curve, bool shown) {
    const bool fromMagnitude = &from == magnitude_;
    const std::vector<QwtPlotCurve*>& own = fromMagnitude ? magnitudeCurves_ : phaseCurves_;
    const std::vector<QwtPlotCurve*>& other = fromMagnitude ? phaseCurves_ : magnitudeCurves_;
    for (std::size_t i = 0; i < own.size() && i < other.size(); ++i) {
        if (own[i] == curve) {
            (fromMagnitude ? phase_ : magnitude_)->showEntry(other[i], shown);
        }
    }
}

void BodePlot::setResponses(std::vector<BodeCurveSpec> responses) {
    for (const BodeCurveSpec& spec : responses) {
        checkSpec(spec);
    }
    pending_.responses = std::move(responses);
    if (isVisible()) {
        buildPending();
    }
}

void BodePlot::setBandwidthMarkers(std::vector<BandwidthMarker> markers) {
    for (const BandwidthMarker& marker : markers) {
        if (!(marker.frequencyHz > 0.0) || !std::isfinite(marker.frequencyHz)) {
            throw std::invalid_argument("bandwidth marker '" + marker.label.toStdString() +
                                        "': frequency " + std::to_string(marker.frequencyHz) +
                                        " Hz cannot be shown on a log axis (expected > 0)");
        }
    }
    pending_.markers = std::move(markers);
    if (isVisible()) {
        buildPending();
    }
}

void BodePlot::showEvent(QShowEvent* event) {
    buildPending(); // before the first paint of the plots
    QWidget::showEvent(event);
}

void BodePlot::buildPending() const {
    if (pending_.responses) {
        buildResponses(*std::exchange(pending_.responses, std::nullopt));
    }
    if (pending_.markers) {
        buildMarkers(*std::exchange(pending_.markers, std::nullopt));
    }
}

void BodePlot::buildResponses(std::vector<BodeCurveSpec> responses) const {
    QHash<QString, bool> shownBefore;
    for (const QwtPlotCurve* curve : magnitudeCurves_) {
        shownBefore.insert(curve->title().text(), curve->isVisible());
    }
    std::vector<std::pair<QwtPlotCurve*, bool>> magnitudes;
    std::vector<std::pair<QwtPlotCurve*, bool>> phases;
    for (BodeCurveSpec& spec : responses) {
        // The curves read the spec's vectors in place; the spec lives as long as they do.
        const auto owned = std::make_shared<const BodeCurveSpec>(std::move(spec));
        const auto count = static_cast<qsizetype>(owned->frequencyHz.size());
        const bool shown = shownBefore.value(owned->title, true);
        magnitudes.emplace_back(
            makeCurve(*owned, {owned, owned->frequencyHz.data(), owned->magnitudeDb.data(), count}),
            shown);
        phases.emplace_back(
            makeCurve(*owned, {owned, owned->frequencyHz.data(), owned->phaseDeg.data(), count}),
            shown);
    }
    magnitudeCurves_.clear();
    phaseCurves_.clear();
    for (std::size_t i = 0; i < magnitudes.size(); ++i) {
        magnitudeCurves_.push_back(magnitudes[i].first);
        phaseCurves_.push_back(phases[i].first);
    }
    syncing_ = true; // each plot fits (or keeps) its own view
    magnitude_->replaceCurves(magnitudes);
    phase_->replaceCurves(phases);
    syncing_ = false;
}

void BodePlot::buildMarkers(const std::vector<BandwidthMarker>& markers) const {
    for (std::vector<QwtPlotMarker*>* list : {&markers_, &phaseMarkers_}) {
        for (QwtPlotMarker* marker : *list) {
            marker->detach();
            delete marker;
        }
        list->clear();
    }
    for (const BandwidthMarker& spec : markers) {
        markers_.push_back(makeBandwidthMarker(spec, true));
        markers_.back()->attach(magnitude_);
        phaseMarkers_.push_back(makeBandwidthMarker(spec, false));
        phaseMarkers_.back()->attach(phase_);
    }
    magnitude_->replot();
    phase_->replot();
}

int BodePlot::responseCount() const {
    buildPending();
    return static_cast<int>(magnitudeCurves_.size());
}

const QwtPlotCurve* BodePlot::magnitudeCurve(int index) const {
    buildPending();
    return magnitudeCurves_.at(static_cast<std::size_t>(index));
}

const QwtPlotCurve* BodePlot::phaseCurve(int index) const {
    buildPending();
    return phaseCurves_.at(static_cast<std::size_t>(index));
}

std::vector<const QwtPlotMarker*> BodePlot::bandwidthMarkers() const {
    buildPending();
    return {markers_.begin(), markers_.end()};
}

InteractivePlot* BodePlot::magnitudePlot() const {
    buildPending();
    return magnitude_;
}

InteractivePlot* BodePlot::phasePlot() const {
    buildPending();
    return phase_;
}

InteractivePlot* BodePlot::currentPlot() const {
    buildPending();
    return static_cast<InteractivePlot*>(clicked_->current()); // it watches only these two
}

void BodePlot::setTitle(const QString& title) {
    magnitude_->setTitle(title);
}

void BodePlot::setEmptyText(const QString& text) {
    magnitude_->setEmptyText(text);
    phase_->setEmptyText(text);
}

bool BodePlot::isZoomed() const {
    return magnitude_->isZoomed() || phase_->isZoomed();
}

void BodePlot::resetZoom() {
    magnitude_->resetZoom(); // the phase plot follows (zoomReset)
}

QString BodePlot::readoutAtFrequency(double frequencyHz) const {
    buildPending();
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
