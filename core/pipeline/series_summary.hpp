#pragma once
// What a time plot needs to know about a long series before it can draw it: the bounds of its
// finite samples and a min/max envelope (the lowest and highest finite sample of every
// kEnvelopeBin samples, in time order). Computing it scans every sample, so for full-length
// series it is done where the series is made (the loader's and the fusion worker's threads),
// never on the GUI thread; the summary is immutable and shared like the series itself.

#include "core/pipeline/series_view.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace vgyro {

struct SeriesPoint {
    double x = 0.0; // time [s] or frequency [Hz]
    double y = 0.0; // the series' own unit
};

// The smallest rectangle holding every finite sample; empty when there is none.
struct SeriesBounds {
    double minX = 0.0;
    double maxX = 0.0;
    double minY = 0.0;
    double maxY = 0.0;
    bool empty = true;
};

struct SeriesSummary {
    static constexpr std::ptrdiff_t kEnvelopeBin = 64;
    SeriesBounds bounds;
    std::vector<SeriesPoint> envelope;
};

using SeriesSummaryPtr = std::shared_ptr<const SeriesSummary>;

// The bounds of the finite samples of `view` (a sample counts when its x and y are finite).
SeriesBounds finiteBounds(const SeriesView& view);

SeriesSummaryPtr summarize(const SeriesView& view);

// The summary of a series made as it is written (a filter's output block by block), so it is
// ready right after the last block: extend() with the samples known up to each block's end,
// then take(). Every end but the series' own is a multiple of kEnvelopeBin, so the bins are
// those of summarize(view), and so are the bits (min and max do not depend on the order).
class SummaryBuilder {
public:
    explicit SummaryBuilder(const SeriesView& view);
    // Summarises the samples from the last end to `end` (at most view.count); throws
    // std::invalid_argument when end splits a bin or goes back.
    void extend(std::ptrdiff_t end);
    std::ptrdiff_t end() const { return end_; }
    // The summary of the samples up to end(); the builder is spent.
    SeriesSummaryPtr take();

private:
    SeriesView view_;
    std::ptrdiff_t end_ = 0;
    std::shared_ptr<SeriesSummary> summary_;
    SeriesBounds bounds_;
};
// Of values over the time stamps timeS (the same length).
SeriesSummaryPtr summarize(const TimeAxis& timeS, const Eigen::VectorXd& values);
// One summary per row of the N x K matrix `rows` over the K time stamps timeS.
std::vector<SeriesSummaryPtr> summarizeRows(const TimeAxis& timeS, const Eigen::MatrixXd& rows);

} // namespace vgyro
