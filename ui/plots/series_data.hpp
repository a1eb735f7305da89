#pragma once
// The one Qwt adapter over result data: a QwtSeriesData<QPointF> reading a SeriesView in place.
// The bounding rectangle (Qwt asks for it on every replot) skips samples whose x or y is not
// finite; it comes from the series' summary when there is one, else it is computed once, when
// the adapter is made.

#include "core/pipeline/series_summary.hpp"
#include "core/pipeline/series_view.hpp"

#include <QPointF>
#include <QRectF>
#include <qwt_series_data.h>

class QwtPlotCurve;

namespace vgyro::ui {

class SeriesData final : public QwtSeriesData<QPointF> {
public:
    explicit SeriesData(SeriesView view, SeriesSummaryPtr summary = nullptr);

    size_t size() const override;
    QPointF sample(size_t i) const override;
    // Qwt's convention for "no finite sample": an invalid rectangle (negative width).
    QRectF boundingRect() const override;

    const SeriesView& view() const { return view_; }
    const SeriesSummary* summary() const { return summary_.get(); }

private:
    SeriesView view_;
    SeriesSummaryPtr summary_;
};

// The view behind a curve whose data is a SeriesData (every curve of the vgyro plots), else
// nullptr.
const SeriesView* seriesViewOf(const QwtPlotCurve& curve);
// The summary of a curve's SeriesData, if it was given one.
const SeriesSummary* seriesSummaryOf(const QwtPlotCurve& curve);

// Qwt's rectangle of the bounds: QRectF(1, 1, -2, -2) when there is no finite sample.
QRectF toRect(const SeriesBounds& bounds);

} // namespace vgyro::ui
