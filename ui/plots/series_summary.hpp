#pragma once
// What a time plot needs to know about a long series before it can draw it: the bounds of its
// finite samples and a min/max envelope (the lowest and highest finite sample of every
// kEnvelopeBin samples, in time order). Computing it scans every sample, so for full-length
// series it is done where the series is made (the loader's and the fusion worker's threads),
// never on the GUI thread; the summary is immutable and shared like the series itself.

#include "ui/plots/series_view.hpp"

#include <Eigen/Core>
#include <QPointF>
#include <QRectF>
#include <memory>
#include <vector>

namespace vgyro::ui {

struct SeriesSummary {
    static constexpr qsizetype kEnvelopeBin = 64;
    // Qwt's convention for "no finite sample": an invalid rectangle (negative width).
    QRectF bounds{1.0, 1.0, -2.0, -2.0};
    std::vector<QPointF> envelope;
};

using SeriesSummaryPtr = std::shared_ptr<const SeriesSummary>;

SeriesSummaryPtr summarize(const SeriesView& view);
// Of values over the time stamps timeS (the same length).
SeriesSummaryPtr summarize(const Eigen::VectorXd& timeS, const Eigen::VectorXd& values);
// One summary per row of the N x K matrix `rows` over the K time stamps timeS.
std::vector<SeriesSummaryPtr> summarizeRows(const Eigen::VectorXd& timeS,
                                            const Eigen::MatrixXd& rows);

} // namespace vgyro::ui
