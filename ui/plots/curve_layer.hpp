#pragma once
// The recent on-screen renderings of one curve, kept as images: a replot in which the curve
// did not change (the gyros, the reference and the differencing model while q_omega moves), or
// shows a series it showed lately (the direct model's after a step back to a recent q_omega),
// blends the image instead of stroking its thousands of segments again. An image is made when
// one of the last kRecentDrawings ways of drawing the curve comes again, so a curve that changes
// at every replot never pays for one; at most that many images (a canvas each) per curve. Only
// the plot canvas is drawn from images; exports (other paint devices) and transformed painters
// always draw directly.

#include "core/pipeline/series_view.hpp"

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QRectF>
#include <functional>
#include <memory>
#include <vector>

class QwtPlot;
class QwtScaleMap;

namespace vgyro::ui {

// True when painter draws on plot's on-screen canvas (or its backing store) untransformed.
bool drawsOnCanvas(const QPainter& painter, const QwtPlot& plot);

class CurveLayer {
public:
    static constexpr std::size_t kRecentDrawings = 3;

    // Everything the drawing of a series depends on besides the painter's hints: the data (its
    // owner watched, not kept alive), the pen and where the axes map it.
    struct Key {
        std::weak_ptr<const void> owner;
        AxisRef x;
        const void* y = nullptr; // the double or float32 values
        std::ptrdiff_t count = 0;
        std::ptrdiff_t yStride = 1;
        QPen pen;
        double xs1 = 0.0, xs2 = 0.0, xp1 = 0.0, xp2 = 0.0;
        double ys1 = 0.0, ys2 = 0.0, yp1 = 0.0, yp2 = 0.0;
        QRectF canvasRect;
        QPainter::RenderHints hints;
        qreal devicePixelRatio = 1.0;

        Key(const SeriesView& series, const QPen& curvePen, const QwtScaleMap& xMap,
            const QwtScaleMap& yMap, const QRectF& rect, const QPainter& painter);
        // Equal data only while its owner lives (a freed buffer's address may be reused).
        bool sameAs(const Key& other) const;
    };

    // Draws with `render` into painter, or, onCanvas (see drawsOnCanvas), from the image kept
    // for `key`.
    void draw(QPainter& painter, bool onCanvas, Key key,
              const std::function<void(QPainter&)>& render);

    // True when the last drawing on the canvas came from a kept image.
    bool lastDrawnFromImage() const { return lastFromImage_; }

private:
    struct Drawing {
        Key key;
        QImage image; // made when the key came again
    };
    std::vector<Drawing> recent_; // most recent first, at most kRecentDrawings
    bool lastFromImage_ = false;
};

} // namespace vgyro::ui
