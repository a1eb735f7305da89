#include "ui/plots/series_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <qwt_plot_curve.h>
#include <utility>

namespace vgyro::ui {

SeriesData::SeriesData(SeriesView view, SeriesSummaryPtr summary)
    : view_(std::move(view))
    , summary_(std::move(summary)) {
    cachedBoundingRect = summary_ ? summary_->bounds : finiteBounds(view_);
}

size_t SeriesData::size() const {
    return view_.count > 0 ? static_cast<size_t>(view_.count) : 0U;
}

QPointF SeriesData::sample(size_t i) const {
    const auto index = static_cast<qsizetype>(i);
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

QRectF finiteBounds(const SeriesView& view) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    double minX = inf;
    double maxX = -inf;
    double minY = inf;
    double maxY = -inf;
    for (qsizetype i = 0; i < view.count; ++i) {
        const double x = view.xAt(i);
        const double y = view.yAt(i);
        if (!std::isfinite(x) || !std::isfinite(y)) {
            continue;
        }
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
    }
    if (minX > maxX) {
        return {1.0, 1.0, -2.0, -2.0};
    }
    return {QPointF(minX, minY), QPointF(maxX, maxY)};
}

} // namespace vgyro::ui
