#include "core/pipeline/series_summary.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <thread>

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

namespace {

// The summary of count samples (x[i], yAt(i)); yAt inlined per kind of view, and the lowest
// and highest value of a bin kept beside their index rather than read again.
template <typename YAt>
SeriesSummaryPtr summarizeSamples(const double* x, std::ptrdiff_t count, const YAt& yAt) {
    auto summary = std::make_shared<SeriesSummary>();
    constexpr double inf = std::numeric_limits<double>::infinity();
    double minX = inf;
    double maxX = -inf;
    double minY = inf;
    double maxY = -inf;
    summary->envelope.reserve(
        static_cast<std::size_t>(2 * (count / SeriesSummary::kEnvelopeBin + 1)));
    for (std::ptrdiff_t bin = 0; bin < count; bin += SeriesSummary::kEnvelopeBin) {
        const std::ptrdiff_t end = std::min(bin + SeriesSummary::kEnvelopeBin, count);
        std::ptrdiff_t low = -1;
        std::ptrdiff_t high = -1;
        std::ptrdiff_t first = -1;
        std::ptrdiff_t last = -1;
        double lowY = 0.0;
        double highY = 0.0;
        for (std::ptrdiff_t i = bin; i < end; ++i) {
            const double y = yAt(i);
            if (!std::isfinite(y) || !std::isfinite(x[i])) {
                continue;
            }
            if (low < 0 || y < lowY) {
                low = i;
                lowY = y;
            }
            if (high < 0 || y > highY) {
                high = i;
                highY = y;
            }
            first = first < 0 ? i : first;
            last = i;
        }
        if (low < 0) {
            continue;
        }
        if (low <= high) {
            summary->envelope.push_back({x[low], lowY});
            summary->envelope.push_back({x[high], highY});
        } else {
            summary->envelope.push_back({x[high], highY});
            summary->envelope.push_back({x[low], lowY});
        }
        minX = std::min(minX, x[first]);
        maxX = std::max(maxX, x[last]);
        minY = std::min(minY, lowY);
        maxY = std::max(maxY, highY);
    }
    if (minX <= maxX) {
        summary->bounds = {minX, maxX, minY, maxY, false};
    }
    return summary;
}

} // namespace

SeriesSummaryPtr summarize(const SeriesView& view) {
    const double* const y = view.y;
    const std::ptrdiff_t stride = view.yStride;
    if (const double* const subtrahend = view.subtrahend) {
        return summarizeSamples(view.x, view.count,
                                [=](std::ptrdiff_t i) { return y[i * stride] - subtrahend[i]; });
    }
    if (stride == 1) {
        return summarizeSamples(view.x, view.count, [=](std::ptrdiff_t i) { return y[i]; });
    }
    return summarizeSamples(view.x, view.count, [=](std::ptrdiff_t i) { return y[i * stride]; });
}

SeriesSummaryPtr summarize(const Eigen::VectorXd& timeS, const Eigen::VectorXd& values) {
    return summarize(
        SeriesView{nullptr, timeS.data(), values.data(), std::min(timeS.size(), values.size()), 1});
}

std::vector<SeriesSummaryPtr> summarizeRows(const Eigen::VectorXd& timeS,
                                            const Eigen::MatrixXd& rows) {
    // Row r on thread r % threads: each summary is made as by one thread, on every core.
    std::vector<SeriesSummaryPtr> summaries(static_cast<std::size_t>(rows.rows()));
    const auto threads = static_cast<Eigen::Index>(std::clamp<long long>(
        std::thread::hardware_concurrency(), 1, std::max<Eigen::Index>(rows.rows(), 1)));
    const auto rowsOfThread = [&](Eigen::Index thread) {
        for (Eigen::Index row = thread; row < rows.rows(); row += threads) {
            summaries[static_cast<std::size_t>(row)] =
                summarize(SeriesView{nullptr, timeS.data(), rows.data() + row,
                                     std::min(timeS.size(), rows.cols()), rows.rows()});
        }
    };
    std::vector<std::future<void>> others;
    for (Eigen::Index thread = 1; thread < threads; ++thread) {
        others.push_back(std::async(std::launch::async, rowsOfThread, thread));
    }
    rowsOfThread(0);
    for (std::future<void>& other : others) {
        other.get();
    }
    return summaries;
}

} // namespace vgyro
