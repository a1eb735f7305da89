#pragma once
// A polyline stroked with Qt's line rasteriser where that looks the same. Qt's raster engine
// strokes a solid pen wider than 1 px by building the outline of the whole polyline and
// filling it (about 2 us per vertex; the slider's new curves spent 16 ms of a step there), but
// rasterises separate segments straight away. Drawn as its segments with flat caps, a polyline
// loses only its joins, which Qwt already breaks every 6 segments and which a 1.5 px pen
// barely shows: a few isolated pixels at sharp corners differ (checked in plots_test).

#include <QPainter>
#include <QPolygonF>

namespace vgyro::ui {

// Strokes polyline with painter's pen: as flat-capped segments on a raster device for a
// solid pen wider than 1 px, else as QwtPainter::drawPolyline does (vector exports keep
// their joins; thinner pens take Qt's cosmetic fast path already).
void strokePolyline(QPainter& painter, const QPolygonF& polyline);

} // namespace vgyro::ui
