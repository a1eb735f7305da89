#include "ui/plots/curve_layer.hpp"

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
    , y(series.y)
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
    if (!onCanvas) {
        render(painter);
        return;
    }
    if (!key_ || !key_->sameAs(key)) {
        key_ = std::make_unique<Key>(std::move(key));
        image_ = QImage(); // a changing curve keeps no image
        render(painter);
        return;
    }
    if (image_.isNull()) {
        const qreal ratio = key_->devicePixelRatio;
        const QRectF rect = key_->canvasRect;
        image_ = QImage((rect.size() * ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
        image_.setDevicePixelRatio(ratio);
        image_.fill(Qt::transparent);
        QPainter layer(&image_);
        layer.setRenderHints(key_->hints);
        layer.translate(-rect.topLeft());
        render(layer);
    }
    painter.drawImage(key_->canvasRect.topLeft(), image_);
}

} // namespace vgyro::ui
