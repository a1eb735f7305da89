#pragma once
// The one Qwt adapter over result data: a QwtSeriesData<QPointF> reading a SeriesView in place.
// The bounding rectangle is computed once, when the adapter is made (Qwt asks for it on every
// replot), and skips samples whose x or y is not finite.

#include "ui/plots/series_view.hpp"

#include <QPointF>
#include <QRectF>
#include <qwt_series_data.h>

class QwtPlotCurve;

namespace vgyro::ui {

class SeriesData final : public QwtSeriesData<QPointF> {
public:
    explicit SeriesData(SeriesView view);

    size_t size() const override;
    QPointF sample(size_t i) const override;
    // Qwt's convention for "no finite sample": an invalid rectangle (negative width).
    QRectF boundingRect() const override;

    const SeriesView& view() const { return view_; }

private:
    SeriesView view_;
};

// The view behind a curve whose data is a SeriesData (every curve of the vgyro plots), else
// nullptr.
const SeriesView* seriesViewOf(const QwtPlotCurve& curve);

// The bounds of the finite samples of `view`, or QRectF(1, 1, -2, -2) when there is none.
QRectF finiteBounds(const SeriesView& view);

} // namespace vgyro::ui
