#include "ui/plots/curve_layer.hpp"

#include <algorithm>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_map.h>

namespace vgyro::ui {

bool drawsOnCanvas(const QPainter& painter, const QwtPlot& plot) {
    const auto* canvas = qobject_cast<const QwtPlotCanvas*>(plot.canvas());
    if (canvas == nullptr || !painter.worldTransform().isIdentity()) {
        return false;
    }
    const QPaintDevice* device = painter.device();
    return device == canvas || (canvas->backingStore() != nullptr &&
                                device == static_cast<const QPaintDevice*>(canvas->backingStore()));
}

CurveLayer::Key::Key(const SeriesView& series, const QPen& curvePen, const QwtScaleMap& xMap,
                     const QwtScaleMap& yMap, const QRectF& rect, const QPainter& painter)
    : owner(series.keepAlive)
    , x(series.x)
    , y(series.yFloat != nullptr ? static_cast<const void*>(series.yFloat) : series.y)
    , count(series.count)
    , yStride(series.yStride)
    , pen(curvePen)
    , xs1(xMap.s1())
    , xs2(xMap.s2())
    , xp1(xMap.p1())
    , xp2(xMap.p2())
    , ys1(yMap.s1())
    , ys2(yMap.s2())
    , yp1(yMap.p1())
    , yp2(yMap.p2())
    , canvasRect(rect)
    , hints(painter.renderHints())
    , devicePixelRatio(painter.device() != nullptr ? painter.device()->devicePixelRatio() : 1.0) {}

bool CurveLayer::Key::sameAs(const Key& other) const {
    const bool sameOwner =
        !owner.expired() && !owner.owner_before(other.owner) && !other.owner.owner_before(owner);
    return sameOwner && x == other.x && y == other.y && count == other.count &&
           yStride == other.yStride && pen == other.pen && xs1 == other.xs1 && xs2 == other.xs2 &&
           xp1 == other.xp1 && xp2 == other.xp2 && ys1 == other.ys1 && ys2 == other.ys2 &&
           yp1 == other.yp1 && yp2 == other.yp2 && canvasRect == other.canvasRect &&
           hints == other.hints && devicePixelRatio == other.devicePixelRatio;
}

void CurveLayer::draw(QPainter& painter, bool onCanvas, Key key,
                      const std::function<void(QPainter&)>& render) {
    lastFromImage_ = false;
    if (!onCanvas) {
        render(painter);
        return;
    }
    // Drawings whose data are gone can never come again.
    std::erase_if(recent_, [](const Drawing& d) { return d.key.owner.expired(); });
    const auto found = std::find_if(recent_.begin(), recent_.end(),
                                    [&](const Drawing& d) { return d.key.sameAs(key); });
    if (found == recent_.end()) {
        recent_.insert(recent_.begin(), Drawing{std::move(key), QImage()});
        if (recent_.size() > kRecentDrawings) {
            recent_.pop_back();
        }
        render(painter);
        return;
    }
    std::rotate(recent_.begin(), found, found + 1); // now the most recent
    Drawing& drawing = recent_.front();
    if (drawing.image.isNull()) {
        const qreal ratio = drawing.key.devicePixelRatio;
        const QRectF rect = drawing.key.canvasRect;
        drawing.image = QImage((rect.size() * ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
        drawing.image.setDevicePixelRatio(ratio);
        drawing.image.fill(Qt::transparent);
        QPainter layer(&drawing.image);
        layer.setRenderHints(drawing.key.hints);
        layer.translate(-rect.topLeft());
        render(layer);
    } else {
        lastFromImage_ = true;
    }
    painter.drawImage(drawing.key.canvasRect.topLeft(), drawing.image);
}

} // namespace vgyro::ui
