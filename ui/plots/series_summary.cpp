#include "ui/plots/series_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vgyro::ui {

SeriesSummaryPtr summarize(const SeriesView& view) {
    auto summary = std::make_shared<SeriesSummary>();
    constexpr double inf = std::numeric_limits<double>::infinity();
    double minX = inf;
    double maxX = -inf;
    double minY = inf;
    double maxY = -inf;
    summary->envelope.reserve(
        static_cast<std::size_t>(2 * (view.count / SeriesSummary::kEnvelopeBin + 1)));
    for (qsizetype bin = 0; bin < view.count; bin += SeriesSummary::kEnvelopeBin) {
        const qsizetype end = std::min(bin + SeriesSummary::kEnvelopeBin, view.count);
        qsizetype low = -1;
        qsizetype high = -1;
        qsizetype first = -1;
        qsizetype last = -1;
        for (qsizetype i = bin; i < end; ++i) {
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
        for (const qsizetype i : {std::min(low, high), std::max(low, high)}) {
            summary->envelope.emplace_back(view.xAt(i), view.yAt(i));
        }
        minX = std::min(minX, view.xAt(first));
        maxX = std::max(maxX, view.xAt(last));
        minY = std::min(minY, view.yAt(low));
        maxY = std::max(maxY, view.yAt(high));
    }
    if (minX <= maxX) {
        summary->bounds = QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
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

} // namespace vgyro::ui
