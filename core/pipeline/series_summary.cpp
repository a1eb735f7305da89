#include "core/pipeline/series_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgyro {

SeriesBounds finiteBounds(const SeriesView& view) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    SeriesBounds bounds{inf, -inf, inf, -inf, true};
    for (std::ptrdiff_t i = 0; i < view.count; ++i) {
        const double x = view.xAt(i);
        const double y = view.yAt(i);
        if (!std::isfinite(x) || !std::isfinite(y)) {
            continue;
        }
        bounds = {std::min(bounds.minX, x), std::max(bounds.maxX, x), std::min(bounds.minY, y),
                  std::max(bounds.maxY, y), false};
    }
    return bounds.empty ? SeriesBounds{} : bounds;
}

SeriesSummaryPtr summarize(const SeriesView& view) {
    auto summary = std::make_shared<SeriesSummary>();
    constexpr double inf = std::numeric_limits<double>::infinity();
    double minX = inf;
    double maxX = -inf;
    double minY = inf;
    double maxY = -inf;
    summary->envelope.reserve(
        static_cast<std::size_t>(2 * (view.count / SeriesSummary::kEnvelopeBin + 1)));
    for (std::ptrdiff_t bin = 0; bin < view.count; bin += SeriesSummary::kEnvelopeBin) {
        const std::ptrdiff_t end = std::min(bin + SeriesSummary::kEnvelopeBin, view.count);
        std::ptrdiff_t low = -1;
        std::ptrdiff_t high = -1;
        std::ptrdiff_t first = -1;
        std::ptrdiff_t last = -1;
        for (std::ptrdiff_t i = bin; i < end; ++i) {
            const double y = view.yAt(i);
            if (!std::isfinite(y) || !std::isfinite(view.xAt(i))) {
                continue;
            }
            low = (low < 0 || y < view.yAt(low)) ? i : low;
            high = (high < 0 || y > view.yAt(high)) ? i : high;
            first = first < 0 ? i : first;
            last = i;
        }
        if (low < 0) {
            continue;
        }
        for (const std::ptrdiff_t i : {std::min(low, high), std::max(low, high)}) {
            summary->envelope.push_back({view.xAt(i), view.yAt(i)});
        }
        minX = std::min(minX, view.xAt(first));
        maxX = std::max(maxX, view.xAt(last));
        minY = std::min(minY, view.yAt(low));
        maxY = std::max(maxY, view.yAt(high));
    }
    if (minX <= maxX) {
        summary->bounds = {minX, maxX, minY, maxY, false};
    }
    return summary;
}

SeriesSummaryPtr summarize(const Eigen::VectorXd& timeS, const Eigen::VectorXd& values) {
    return summarize(
        SeriesView{nullptr, timeS.data(), values.data(), std::min(timeS.size(), values.size()), 1});
}

std::vector<SeriesSummaryPtr> summarizeRows(const Eigen::VectorXd& timeS,
                                            const Eigen::MatrixXd& rows) {
    std::vector<SeriesSummaryPtr> summaries;
    for (Eigen::Index row = 0; row < rows.rows(); ++row) {
        summaries.push_back(
            summarize(SeriesView{nullptr, timeS.data(), rows.data() + row,
                                 std::min(timeS.size(), rows.cols()), rows.rows()}));
    }
    return summaries;
}

} // namespace vgyro
