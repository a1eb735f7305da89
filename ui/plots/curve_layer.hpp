#pragma once
// The last on-screen rendering of one curve, kept as an image: a replot in which the curve did
// not change (the gyros, the reference and the differencing model while q_omega moves) blends
// the image instead of stroking its thousands of segments again. An image is made when a curve
// is drawn the same way twice in a row, so a curve that changes at every replot (the direct
// model's) never pays for one. Only the plot canvas is drawn from images; exports (other paint
// devices) and transformed painters always draw directly.

#include "core/pipeline/series_view.hpp"

#include <QImage>
#include <QPainter>
#include <QPen>
#include <QRectF>
#include <functional>
#include <memory>

class QwtPlot;
class QwtScaleMap;

namespace vgyro::ui {

// True when painter draws on plot's on-screen canvas (or its backing store) untransformed.
bool drawsOnCanvas(const QPainter& painter, const QwtPlot& plot);

class CurveLayer {
public:
    // Everything the drawing of a series depends on besides the painter's hints: the data (its
    // owner watched, not kept alive), the pen and where the axes map it.
    struct Key {
        std::weak_ptr<const void> owner;
        const double* x = nullptr;
        const double* y = nullptr;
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

    bool hasImage() const { return !image_.isNull(); }

private:
    std::unique_ptr<Key> key_; // of the last drawing on the canvas
    QImage image_;             // of key_, once it was drawn twice
};

} // namespace vgyro::ui
