#include "ui/plots/allan_plot.hpp"

#include "core/model/units.hpp"
#include "ui/plots/band_edge_dragger.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/series_data.hpp"

#include <QEvent>
#include <QHash>
#include <QMouseEvent>
#include <QPen>
#include <QVector>
#include <algorithm>
#include <cmath>
#include <optional>
#include <qwt_interval_symbol.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro::ui {

namespace {

constexpr double activeWidthPx = 2.2;
constexpr double otherWidthPx = 1.3;
constexpr double activeFitLineWidthPx = 2.0;
constexpr double otherFitLineWidthPx = 1.2;
constexpr int symbolSizePx = 5;
constexpr int barWidthPx = 6;
constexpr int barAlpha = 150;
constexpr int bandFillAlpha = 45;
constexpr int bandEdgeAlpha = 170;
constexpr double clickTolerancePx = 4.0; // a press and release this close are a click
constexpr double pickTolerancePx = 10.0; // a click this close to a curve selects it
constexpr double rrwReadTauS = 3.0;      // the +1/2 line is K at tau = 3 s (IEEE Std 952)

void requirePositive(const AllanChannel& channel, const char* what, std::size_t point,
                     double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        std::ostringstream message;
        message << "Allan channel '" << channel.title.toStdString() << "': " << what << " at point "
                << point + 1 << " is " << value << " (a log-log plot needs values > 0)";
        throw std::invalid_argument(message.str());
    }
}

void checkChannel(const AllanChannel& channel) {
    const AllanCurve& c = channel.curve;
    const std::size_t n = c.tauS.size();
    if (c.adevDps.size() != n || c.lowerDps.size() != n || c.upperDps.size() != n) {
        std::ostringstream message;
        message << "Allan channel '" << channel.title.toStdString() << "': " << n << " taus, "
                << c.adevDps.size() << " deviations, " << c.lowerDps.size() << " lower and "
                << c.upperDps.size() << " upper bounds (expected equal lengths)";
        throw std::invalid_argument(message.str());
    }
    for (std::size_t i = 0; i < n; ++i) {
        requirePositive(channel, "tau", i, c.tauS[i]);
        requirePositive(channel, "ADEV", i, c.adevDps[i]);
        requirePositive(channel, "lower bound", i, c.lowerDps[i]);
        requirePositive(channel, "upper bound", i, c.upperDps[i]);
    }
}

SeriesView adevView(const AllanCurve& curve) {
    std::vector<double> adevDegPerHour(curve.adevDps.size());
    std::transform(curve.adevDps.begin(), curve.adevDps.end(), adevDegPerHour.begin(),
                   units::dpsToDegPerHour);
    return SeriesView::owning(curve.tauS, std::move(adevDegPerHour));
}

QVector<QwtIntervalSample> errorBarSamples(const AllanCurve& curve) {
    QVector<QwtIntervalSample> samples;
    samples.reserve(static_cast<qsizetype>(curve.tauS.size()));
    for (std::size_t i = 0; i < curve.tauS.size(); ++i) {
        samples.append(QwtIntervalSample(curve.tauS[i], units::dpsToDegPerHour(curve.lowerDps[i]),
                                         units::dpsToDegPerHour(curve.upperDps[i])));
    }
    return samples;
}

// Two points of sigma(tau) = sigmaRef (tau / tauRef)^slope, in deg/h, over tau0..tau1.
QVector<QPointF> powerLine(double sigmaRefDps, double tauRefS, double slope, double tau0S,
                           double tau1S) {
    QVector<QPointF> points;
    for (const double tau : {tau0S, tau1S}) {
        points.append(
            QPointF(tau, units::dpsToDegPerHour(sigmaRefDps * std::pow(tau / tauRefS, slope))));
    }
    return points;
}

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
    const QPointF ab = b - a;
    const double lengthSquared = QPointF::dotProduct(ab, ab);
    const double t = lengthSquared > 0.0
                         ? std::clamp(QPointF::dotProduct(p - a, ab) / lengthSquared, 0.0, 1.0)
                         : 0.0;
    const QPointF nearest = a + t * ab;
    return std::hypot(p.x() - nearest.x(), p.y() - nearest.y());
}

QwtPlotZoneItem* makeBand() {
    auto* band = new QwtPlotZoneItem();
    band->setOrientation(Qt::Vertical); // an interval of the x (tau) axis
    band->setZ(5.0);                    // under the curves
    band->setItemAttribute(QwtPlotItem::AutoScale, false);
    band->setVisible(false);
    return band;
}

QwtPlotMarker* makeBandLabel(const QString& text) {
    auto* marker = new QwtPlotMarker(text);
    marker->setLineStyle(QwtPlotMarker::VLine);
    marker->setLinePen(QPen(Qt::NoPen));
    marker->setLabel(QwtText(text));
    marker->setLabelAlignment(Qt::AlignHCenter | Qt::AlignTop);
    marker->setItemAttribute(QwtPlotItem::AutoScale, false);
    marker->setVisible(false);
    return marker;
}

} // namespace

AllanPlot::AllanPlot(QWidget* parent)
    : InteractivePlot(parent) {
    setAxisTitle(QwtAxis::XBottom, QStringLiteral("cluster time tau [s]"));
    setAxisTitle(QwtAxis::YLeft, QStringLiteral("Allan deviation [deg/h]"));
    setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine());
    setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine());

    arwBand_ = makeBand();
    rrwBand_ = makeBand();
    arwBandLabel_ = makeBandLabel(QStringLiteral("ARW fit"));
    rrwBandLabel_ = makeBandLabel(QStringLiteral("RRW fit"));
    for (QwtPlotItem* item :
         std::initializer_list<QwtPlotItem*>{arwBand_, rrwBand_, arwBandLabel_, rrwBandLabel_}) {
        item->attach(this); // owned by the plot
    }
    dragger_ = new BandEdgeDragger(*this);
    dragger_->setBands({arwBand_, rrwBand_});
    connect(dragger_, &BandEdgeDragger::bandDragged, this,
            [this](QwtPlotZoneItem* band, const QwtInterval& interval) {
                onBandDragged(band, interval.minValue(), interval.maxValue());
            });

    setEmptyText(QStringLiteral("no Allan deviation"));
    setHasData(false);
}

AllanPlot::~AllanPlot() {
    // The canvas outlives this part of the object and still gets events (see InteractivePlot).
    canvas()->removeEventFilter(dragger_);
    canvas()->removeEventFilter(this);
}

void AllanPlot::setChannels(std::vector<AllanChannel> channels) {
    for (const AllanChannel& channel : channels) {
        checkChannel(channel);
    }
    QHash<QString, bool> shownBefore;
    for (const ChannelItems& channel : channels_) {
        shownBefore.insert(channel.data.title, channel.adev->isVisible());
    }
    clearEntries();
    channels_.clear();
    channels_.reserve(channels.size());
    if (activeChannel_ >= static_cast<int>(channels.size())) {
        activeChannel_ = 0;
    }
    bool hasData = false;
    for (AllanChannel& spec : channels) {
        hasData = hasData || !spec.curve.tauS.empty();
        ChannelItems items;
        items.adev = new QwtPlotCurve(spec.title);
        items.adev->setData(new SeriesData(adevView(spec.curve)));
        items.adev->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(spec.color),
                                            QPen(spec.color), QSize(symbolSizePx, symbolSizePx)));
        items.adev->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        items.adev->setZ(30.0);

        items.bars = new QwtPlotIntervalCurve(spec.title + QStringLiteral(" 1-sigma bounds"));
        items.bars->setStyle(QwtPlotIntervalCurve::NoCurve);
        auto* barSymbol = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
        barSymbol->setWidth(barWidthPx);
        barSymbol->setPen(QPen(PlotStyle::withAlpha(spec.color, barAlpha), 1.0));
        items.bars->setSymbol(barSymbol);
        items.bars->setSamples(errorBarSamples(spec.curve));
        items.bars->setZ(25.0);

        for (QwtPlotCurve** line : {&items.arwLine, &items.rrwLine}) {
            *line = new QwtPlotCurve(spec.title + (line == &items.arwLine
                                                       ? QStringLiteral(" ARW line")
                                                       : QStringLiteral(" RRW line")));
            (*line)->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            // The lines run beyond the data; they must not stretch the axes.
            (*line)->setItemAttribute(QwtPlotItem::AutoScale, false);
        }
        items.data = std::move(spec);
        channels_.push_back(std::move(items));
        ChannelItems& added = channels_.back();
        addEntry(added.adev, {added.bars, added.arwLine, added.rrwLine},
                 shownBefore.value(added.data.title, true));
    }
    styleForActiveChannel();
    setHasData(hasData);
    if (isZoomed()) {
        replot();
    } else {
        fitToData();
    }
}

void AllanPlot::setFit(int channel, const NoiseFit& fit) {
    if (channel < 0 || channel >= channelCount()) {
        throw std::out_of_range("Allan plot: no channel " + std::to_string(channel) + " (has " +
                                std::to_string(channelCount()) + ")");
    }
    ChannelItems& items = channels_[static_cast<std::size_t>(channel)];
    items.data.fit = fit;
    updateFitLines(items, channel == activeChannel_);
    updateBands();
    replot();
}

void AllanPlot::setActiveChannel(int channel) {
    if (channel < 0 || channel >= channelCount() || channel == activeChannel_) {
        return;
    }
    activeChannel_ = channel;
    styleForActiveChannel();
    replot();
    Q_EMIT activeChannelChanged(channel);
}

TauBounds AllanPlot::bandBounds(const AllanCurve& curve, const TauRegion& region) {
    const std::vector<double>& tau = curve.tauS;
    if (tau.empty()) {
        return {region.minTauS, region.maxTauS};
    }
    const auto firstIt = std::lower_bound(tau.begin(), tau.end(), region.minTauS);
    const auto lastIt = std::upper_bound(tau.begin(), tau.end(), region.maxTauS);
    if (firstIt == tau.end() || lastIt == tau.begin() || firstIt >= lastIt) {
        return {region.minTauS, region.maxTauS};
    }
    const auto first = static_cast<std::size_t>(firstIt - tau.begin());
    const auto last = static_cast<std::size_t>(lastIt - tau.begin()) - 1;
    // Half a log step at the ends: the step to the one neighbour there is.
    const double endStep = tau.size() > 1 ? std::sqrt(tau[1] / tau[0]) : 1.1;
    const double lastStep = tau.size() > 1 ? std::sqrt(tau.back() / tau[tau.size() - 2]) : 1.1;
    const double lower = first > 0 ? std::sqrt(tau[first - 1] * tau[first]) : tau[first] / endStep;
    const double upper =
        last + 1 < tau.size() ? std::sqrt(tau[last] * tau[last + 1]) : tau[last] * lastStep;
    return {lower, upper};
}

void AllanPlot::styleForActiveChannel() {
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        ChannelItems& channel = channels_[c];
        const bool active = static_cast<int>(c) == activeChannel_;
        channel.adev->setPen(QPen(channel.data.color, active ? activeWidthPx : otherWidthPx));
        // The active channel's lines darker and over every curve, the others' under them.
        const QPen linePen(active ? channel.data.color.darker(150) : channel.data.color,
                           active ? activeFitLineWidthPx : otherFitLineWidthPx, Qt::DashLine);
        for (QwtPlotCurve* line : {channel.arwLine, channel.rrwLine}) {
            line->setPen(linePen);
            line->setZ(active ? 40.0 : 20.0);
        }
        updateFitLines(channel, active);
    }
    updateBands();
}

void AllanPlot::updateFitLines(ChannelItems& channel, bool active) {
    const AllanCurve& curve = channel.data.curve;
    const NoiseFit& fit = channel.data.fit;
    // The active channel's lines cross the whole tau range (through tau = 1 s and 3 s, where
    // they are read); the others' only their fit region, so many channels stay legible.
    const auto span = [&](const TauRegion& region) {
        return active && !curve.tauS.empty() ? TauBounds{curve.tauS.front(), curve.tauS.back()}
                                             : bandBounds(curve, region);
    };
    QVector<QPointF> arw;
    if (fit.arw) {
        const TauBounds b = span(fit.arw->region);
        arw = powerLine(fit.arw->arwDpsPerSqrtHz, 1.0, -0.5, b.minTauS, b.maxTauS);
    }
    channel.arwLine->setSamples(arw);
    QVector<QPointF> rrw;
    if (fit.rrw) {
        const TauBounds b = span(fit.rrw->region);
        rrw = powerLine(fit.rrw->rrwDpsPerSqrtS, rrwReadTauS, 0.5, b.minTauS, b.maxTauS);
    }
    channel.rrwLine->setSamples(rrw);
}

void AllanPlot::updateBands() {
    const ChannelItems* active =
        activeChannel_ >= 0 && activeChannel_ < channelCount() &&
                channels_[static_cast<std::size_t>(activeChannel_)].adev->isVisible()
            ? &channels_[static_cast<std::size_t>(activeChannel_)]
            : nullptr;
    const auto place = [&](QwtPlotZoneItem* band, QwtPlotMarker* label,
                           const std::optional<TauRegion>& region) {
        const bool shown = active != nullptr && region.has_value();
        band->setVisible(shown);
        label->setVisible(shown);
        if (!shown) {
            return;
        }
        const TauBounds bounds = bandBounds(active->data.curve, *region);
        const QColor color = active->data.color;
        band->setInterval(bounds.minTauS, bounds.maxTauS);
        band->setBrush(PlotStyle::withAlpha(color, bandFillAlpha));
        band->setPen(PlotStyle::withAlpha(color, bandEdgeAlpha), 1.0, Qt::SolidLine);
        label->setXValue(std::sqrt(bounds.minTauS * bounds.maxTauS));
        QwtText text = label->label();
        text.setColor(color.darker(130));
        label->setLabel(text);
    };
    const NoiseFit* fit = active != nullptr ? &active->data.fit : nullptr;
    place(arwBand_, arwBandLabel_,
          fit != nullptr && fit->arw ? std::optional<TauRegion>(fit->arw->region) : std::nullopt);
    place(rrwBand_, rrwBandLabel_,
          fit != nullptr && fit->rrw ? std::optional<TauRegion>(fit->rrw->region) : std::nullopt);
}

void AllanPlot::onBandDragged(QwtPlotZoneItem* band, double minTauS, double maxTauS) {
    const NoiseTerm term = band == arwBand_ ? NoiseTerm::Arw : NoiseTerm::Rrw;
    Q_EMIT fitRegionChanged(activeChannel_, term, TauBounds{minTauS, maxTauS});
}

void AllanPlot::entryShownChanged(QwtPlotItem*, bool) {
    updateBands();
}

const QwtPlotCurve* AllanPlot::adevCurve(int channel) const {
    return channels_.at(static_cast<std::size_t>(channel)).adev;
}

const QwtPlotIntervalCurve* AllanPlot::errorBars(int channel) const {
    return channels_.at(static_cast<std::size_t>(channel)).bars;
}

const QwtPlotCurve* AllanPlot::fitLine(int channel, NoiseTerm term) const {
    const ChannelItems& items = channels_.at(static_cast<std::size_t>(channel));
    return term == NoiseTerm::Arw ? items.arwLine : items.rrwLine;
}

const QwtPlotZoneItem* AllanPlot::fitBand(NoiseTerm term) const {
    return term == NoiseTerm::Arw ? arwBand_ : rrwBand_;
}

QString AllanPlot::readoutText(const QPointF& position) const {
    return readoutAtTau(position.x());
}

QString AllanPlot::readoutAtTau(double tauS) const {
    QString text = QStringLiteral("tau = %1 s").arg(tauS, 0, 'g', 4);
    for (const ChannelItems& channel : channels_) {
        const SeriesView* view = seriesViewOf(*channel.adev);
        if (!channel.adev->isVisible() || view == nullptr || !view->spans(tauS)) {
            continue;
        }
        const qsizetype i = nearestSampleIndex(view->x, view->count, tauS);
        text += QStringLiteral("\n%1: %2 deg/h at %3 s")
                    .arg(channel.data.title)
                    .arg(view->yAt(i), 0, 'g', 4)
                    .arg(view->xAt(i), 0, 'g', 4);
    }
    return text;
}

int AllanPlot::channelNear(const QPointF& pixel) const {
    const QwtScaleMap xMap = canvasMap(QwtAxis::XBottom);
    const QwtScaleMap yMap = canvasMap(QwtAxis::YLeft);
    int nearest = -1;
    double nearestDistance = pickTolerancePx;
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        const SeriesView* view = seriesViewOf(*channels_[c].adev);
        if (!channels_[c].adev->isVisible() || view == nullptr) {
            continue;
        }
        for (qsizetype i = 0; i + 1 < view->count; ++i) {
            const QPointF a(xMap.transform(view->xAt(i)), yMap.transform(view->yAt(i)));
            const QPointF b(xMap.transform(view->xAt(i + 1)), yMap.transform(view->yAt(i + 1)));
            const double distance = distanceToSegment(pixel, a, b);
            if (distance < nearestDistance) {
                nearestDistance = distance;
                nearest = static_cast<int>(c);
            }
        }
    }
    return nearest;
}

bool AllanPlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == canvas()) {
        if (event->type() == QEvent::MouseButtonPress) {
            const auto* mouse = static_cast<QMouseEvent*>(event);
            leftPressed_ = mouse->button() == Qt::LeftButton;
            pressPixel_ = mouse->position();
        } else if (event->type() == QEvent::MouseButtonRelease && leftPressed_) {
            const auto* mouse = static_cast<QMouseEvent*>(event);
            leftPressed_ = false;
            const QPointF moved = mouse->position() - pressPixel_;
            if (mouse->button() == Qt::LeftButton &&
                std::abs(moved.x()) + std::abs(moved.y()) <= clickTolerancePx) {
                if (const int channel = channelNear(mouse->position()); channel >= 0) {
                    setActiveChannel(channel);
                }
            }
        }
    }
    return InteractivePlot::eventFilter(watched, event);
}

} // namespace vgyro::ui
