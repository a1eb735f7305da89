#include "ui/plots/polyline_stroke.hpp"

#include <QLineF>
#include <QPaintEngine>
#include <QPen>
#include <qwt_painter.h>
#include <vector>

namespace vgyro::ui {

void strokePolyline(QPainter& painter, const QPolygonF& polyline) {
    const QPen pen = painter.pen();
    const QPaintEngine* engine = painter.paintEngine();
    if (engine == nullptr || engine->type() != QPaintEngine::Raster ||
        pen.style() != Qt::SolidLine || pen.widthF() <= 1.0 || polyline.size() < 2) {
        QwtPainter::drawPolyline(&painter, polyline);
        return;
    }
    std::vector<QLineF> segments;
    segments.reserve(static_cast<std::size_t>(polyline.size() - 1));
    for (qsizetype i = 1; i < polyline.size(); ++i) {
        segments.emplace_back(polyline[i - 1], polyline[i]);
    }
    QPen flat = pen;
    flat.setCapStyle(Qt::FlatCap);
    painter.setPen(flat);
    painter.drawLines(segments.data(), static_cast<int>(segments.size()));
    painter.setPen(pen);
}

} // namespace vgyro::ui
