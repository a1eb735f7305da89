#include "ui/plots/band_edge_dragger.hpp"

#include <QEvent>
#include <QMouseEvent>
#include <QWidget>
#include <algorithm>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_map.h>
#include <utility>

namespace vgyro::ui {

BandEdgeDragger::BandEdgeDragger(QwtPlot& plot)
    : QObject(&plot)
    , plot_(plot) {
    plot_.canvas()->installEventFilter(this);
}

void BandEdgeDragger::setBands(std::vector<QwtPlotZoneItem*> bands) {
    bands_ = std::move(bands);
    dragged_ = nullptr;
}

BandEdgeDragger::Grab BandEdgeDragger::edgeAt(double pixelX) const {
    Grab best;
    double bestDistance = grabTolerancePx;
    for (QwtPlotZoneItem* band : bands_) {
        if (!band->isVisible() || !band->interval().isValid()) {
            continue;
        }
        const QwtScaleMap map = plot_.canvasMap(band->xAxis());
        for (const bool minEdge : {true, false}) {
            const double value =
                minEdge ? band->interval().minValue() : band->interval().maxValue();
            const double distance = std::abs(map.transform(value) - pixelX);
            if (distance <= bestDistance) {
                bestDistance = distance;
                best = {band, minEdge};
            }
        }
    }
    return best;
}

void BandEdgeDragger::dragTo(double pixelX) {
    const QwtScaleMap map = plot_.canvasMap(dragged_->xAxis());
    const QwtInterval interval = dragged_->interval();
    const double minPx = map.transform(interval.minValue());
    const double maxPx = map.transform(interval.maxValue());
    const double canvasLeft = std::min(map.p1(), map.p2());
    const double canvasRight = std::max(map.p1(), map.p2());
    if (draggingMinEdge_) {
        const double x = std::clamp(pixelX, canvasLeft, maxPx - minimumWidthPx);
        dragged_->setInterval(map.invTransform(x), interval.maxValue());
    } else {
        const double x = std::clamp(pixelX, minPx + minimumWidthPx, canvasRight);
        dragged_->setInterval(interval.minValue(), map.invTransform(x));
    }
    plot_.replot();
}

bool BandEdgeDragger::eventFilter(QObject* watched, QEvent* event) {
    if (watched != plot_.canvas()) {
        return false;
    }
    QWidget* canvas = plot_.canvas();
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) {
            return false;
        }
        const Grab grab = edgeAt(mouse->position().x());
        if (grab.band == nullptr) {
            return false;
        }
        dragged_ = grab.band;
        draggingMinEdge_ = grab.minEdge;
        return true;
    }
    case QEvent::MouseMove: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (dragged_ != nullptr) {
            dragTo(mouse->position().x());
            return true;
        }
        // Hover: show that the edge can be grabbed.
        const bool onEdge = edgeAt(mouse->position().x()).band != nullptr;
        if (onEdge != cursorSet_) {
            cursorSet_ = onEdge;
            if (onEdge) {
                canvas->setCursor(Qt::SizeHorCursor);
            } else {
                canvas->unsetCursor();
            }
        }
        return false;
    }
    case QEvent::MouseButtonRelease: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (dragged_ == nullptr || mouse->button() != Qt::LeftButton) {
            return false;
        }
        dragTo(mouse->position().x());
        QwtPlotZoneItem* band = std::exchange(dragged_, nullptr);
        Q_EMIT bandDragged(band, band->interval());
        return true;
    }
    default:
        return false;
    }
}

} // namespace vgyro::ui
