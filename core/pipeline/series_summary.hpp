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
// Of values over the time stamps timeS (the same length).
SeriesSummaryPtr summarize(const Eigen::VectorXd& timeS, const Eigen::VectorXd& values);
// One summary per row of the N x K matrix `rows` over the K time stamps timeS.
std::vector<SeriesSummaryPtr> summarizeRows(const Eigen::VectorXd& timeS,
                                            const Eigen::MatrixXd& rows);

} // namespace vgyro
