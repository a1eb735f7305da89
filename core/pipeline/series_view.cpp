#include "core/pipeline/series_view.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro {

namespace {

struct OwnedSeries {
    std::vector<double> x;
    std::vector<double> y;
};

} // namespace

SeriesView SeriesView::owning(std::vector<double> x, std::vector<double> y) {
    if (x.size() != y.size()) {
        throw std::invalid_argument("series: " + std::to_string(x.size()) + " x values but " +
                                    std::to_string(y.size()) + " y values");
    }
    auto owned = std::make_shared<const OwnedSeries>(OwnedSeries{std::move(x), std::move(y)});
    SeriesView view;
    view.x = owned->x.data();
    view.y = owned->y.data();
    view.count = static_cast<std::ptrdiff_t>(owned->x.size());
    view.keepAlive = std::move(owned);
    return view;
}

SeriesView SeriesView::ofFloats(std::shared_ptr<const void> keepAlive, const AxisRef& x,
                                const float* values, std::ptrdiff_t count) {
    SeriesView view;
    view.keepAlive = std::move(keepAlive);
    view.x = x;
    view.count = count;
    view.yFloat = values;
    return view;
}

std::ptrdiff_t nearestSampleIndex(const AxisRef& x, std::ptrdiff_t count, double at) {
    if (count <= 0) {
        return -1;
    }
    const std::ptrdiff_t above = lowerBoundIndex(x, count, at);
    if (above == 0) {
        return 0;
    }
    if (above == count) {
        return count - 1;
    }
    const std::ptrdiff_t below = above - 1;
    return (at - x(below) <= x(above) - at) ? below : above;
}

} // namespace vgyro
