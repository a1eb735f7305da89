#include "ui/plots/series_data.hpp"

#include <qwt_plot_curve.h>
#include <utility>

namespace vgyro::ui {

SeriesData::SeriesData(SeriesView view, SeriesSummaryPtr summary)
    : view_(std::move(view))
    , summary_(std::move(summary)) {
    cachedBoundingRect = toRect(summary_ ? summary_->bounds : finiteBounds(view_));
}

size_t SeriesData::size() const {
    return view_.count > 0 ? static_cast<size_t>(view_.count) : 0U;
}

QPointF SeriesData::sample(size_t i) const {
    const auto index = static_cast<std::ptrdiff_t>(i);
    return {view_.xAt(index), view_.yAt(index)};
}

QRectF SeriesData::boundingRect() const {
    return cachedBoundingRect;
}

const SeriesView* seriesViewOf(const QwtPlotCurve& curve) {
    const auto* data = dynamic_cast<const SeriesData*>(curve.data());
    return data == nullptr ? nullptr : &data->view();
}

const SeriesSummary* seriesSummaryOf(const QwtPlotCurve& curve) {
    const auto* data = dynamic_cast<const SeriesData*>(curve.data());
    return data == nullptr ? nullptr : data->summary();
}

QRectF toRect(const SeriesBounds& bounds) {
    if (bounds.empty) {
        return {1.0, 1.0, -2.0, -2.0};
    }
    return {QPointF(bounds.minX, bounds.minY), QPointF(bounds.maxX, bounds.maxY)};
}

} // namespace vgyro::ui
