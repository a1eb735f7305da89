#include "core/pipeline/series_summary.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <stdexcept>
#include <string>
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

std::ptrdiff_t SeriesSummary::envelopeSampleBefore(std::ptrdiff_t i) const {
    // Back over the bins without a finite sample (a gap of NaN) to the nearest one with.
    const auto bins = static_cast<std::ptrdiff_t>(envelope.size());
    for (std::ptrdiff_t bin = std::min(bins, (i + kEnvelopeBin - 1) / kEnvelopeBin) - 1; bin >= 0;
         --bin) {
        const EnvelopeBin& extremes = envelope[static_cast<std::size_t>(bin)];
        if (extremes.empty()) {
            continue;
        }
        if (const std::ptrdiff_t later = bin * kEnvelopeBin + extremes.later; later < i) {
            return later;
        }
        if (const std::ptrdiff_t earlier = bin * kEnvelopeBin + extremes.earlier; earlier < i) {
            return earlier;
        }
    }
    return -1;
}

std::ptrdiff_t SeriesSummary::envelopeSampleFrom(std::ptrdiff_t i) const {
    const auto bins = static_cast<std::ptrdiff_t>(envelope.size());
    for (std::ptrdiff_t bin = std::max<std::ptrdiff_t>(i, 0) / kEnvelopeBin; bin < bins; ++bin) {
        const EnvelopeBin& extremes = envelope[static_cast<std::size_t>(bin)];
        if (extremes.empty()) {
            continue;
        }
        if (const std::ptrdiff_t earlier = bin * kEnvelopeBin + extremes.earlier; earlier >= i) {
            return earlier;
        }
        if (const std::ptrdiff_t later = bin * kEnvelopeBin + extremes.later; later >= i) {
            return later;
        }
    }
    return -1;
}

namespace {

// Appends the bins of samples [first, end) (x[i], yAt(i)) to envelope and widens bounds; yAt
// inlined per kind of view, and the lowest and highest value of a bin kept beside their index
// rather than read again.
template <typename YAt>
void summarizeSamples(const AxisRef& x, std::ptrdiff_t first, std::ptrdiff_t end, const YAt& yAt,
                      std::vector<EnvelopeBin>& envelope, SeriesBounds& bounds) {
    for (std::ptrdiff_t bin = first; bin < end; bin += SeriesSummary::kEnvelopeBin) {
        const std::ptrdiff_t binEnd = std::min(bin + SeriesSummary::kEnvelopeBin, end);
        std::ptrdiff_t low = -1;
        std::ptrdiff_t high = -1;
        std::ptrdiff_t firstFinite = -1;
        std::ptrdiff_t last = -1;
        double lowY = 0.0;
        double highY = 0.0;
        for (std::ptrdiff_t i = bin; i < binEnd; ++i) {
            const double y = yAt(i);
            // A uniform axis (no stored values) is finite throughout.
            if (!std::isfinite(y) || (x.values != nullptr && !std::isfinite(x.values[i]))) {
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
            firstFinite = firstFinite < 0 ? i : firstFinite;
            last = i;
        }
        if (low < 0) {
            envelope.emplace_back();
            continue;
        }
        envelope.push_back({static_cast<std::uint8_t>(std::min(low, high) - bin),
                            static_cast<std::uint8_t>(std::max(low, high) - bin)});
        bounds.minX = std::min(bounds.minX, x(firstFinite));
        bounds.maxX = std::max(bounds.maxX, x(last));
        bounds.minY = std::min(bounds.minY, lowY);
        bounds.maxY = std::max(bounds.maxY, highY);
    }
}

} // namespace

SummaryBuilder::SummaryBuilder(const SeriesView& view)
    : view_(view)
    , summary_(std::make_shared<SeriesSummary>()) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    bounds_ = {inf, -inf, inf, -inf, true};
    summary_->envelope.reserve(static_cast<std::size_t>(
        (view.count + SeriesSummary::kEnvelopeBin - 1) / SeriesSummary::kEnvelopeBin));
}

void SummaryBuilder::extend(std::ptrdiff_t end) {
    if (end < end_ || end > view_.count ||
        (end != view_.count && end % SeriesSummary::kEnvelopeBin != 0)) {
        throw std::invalid_argument("summary of " + std::to_string(view_.count) +
                                    " samples: cannot extend from " + std::to_string(end_) +
                                    " to " + std::to_string(end) + " (ends are multiples of " +
                                    std::to_string(SeriesSummary::kEnvelopeBin) + ")");
    }
    const double* const y = view_.y;
    const std::ptrdiff_t stride = view_.yStride;
    std::vector<EnvelopeBin>& envelope = summary_->envelope;
    if (const float* const values = view_.yFloat) {
        summarizeSamples(
            view_.x, end_, end,
            [=](std::ptrdiff_t i) { return static_cast<double>(values[i * stride]); }, envelope,
            bounds_);
    } else if (const double* const subtrahend = view_.subtrahend) {
        summarizeSamples(
            view_.x, end_, end, [=](std::ptrdiff_t i) { return y[i * stride] - subtrahend[i]; },
            envelope, bounds_);
    } else if (stride == 1) {
        summarizeSamples(
            view_.x, end_, end, [=](std::ptrdiff_t i) { return y[i]; }, envelope, bounds_);
    } else {
        summarizeSamples(
            view_.x, end_, end, [=](std::ptrdiff_t i) { return y[i * stride]; }, envelope, bounds_);
    }
    end_ = end;
}

SeriesSummaryPtr SummaryBuilder::take() {
    if (bounds_.minX <= bounds_.maxX) {
        summary_->bounds = {bounds_.minX, bounds_.maxX, bounds_.minY, bounds_.maxY, false};
    }
    return std::move(summary_);
}

SeriesSummaryPtr summarize(const SeriesView& view) {
    SummaryBuilder builder(view);
    builder.extend(view.count);
    return builder.take();
}

SeriesSummaryPtr summarize(const TimeAxis& timeS, const Eigen::VectorXd& values) {
    return summarize(
        SeriesView{nullptr, timeS.ref(), values.data(), std::min(timeS.size(), values.size()), 1});
}

std::vector<SeriesSummaryPtr> summarizeRows(const TimeAxis& timeS, const Eigen::MatrixXd& rows) {
    // Row r on thread r % threads: each summary is made as by one thread, on every core.
    std::vector<SeriesSummaryPtr> summaries(static_cast<std::size_t>(rows.rows()));
    const auto threads = static_cast<Eigen::Index>(std::clamp<long long>(
        std::thread::hardware_concurrency(), 1, std::max<Eigen::Index>(rows.rows(), 1)));
    const auto rowsOfThread = [&](Eigen::Index thread) {
        for (Eigen::Index row = thread; row < rows.rows(); row += threads) {
            summaries[static_cast<std::size_t>(row)] =
                summarize(SeriesView{nullptr, timeS.ref(), rows.data() + row,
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
