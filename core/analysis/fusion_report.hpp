#pragma once
// Runs both fusion models over a recording and tabulates them like the paper's Tables
// 2-5: one row per q_omega of the direct model, the differencing model, every gyro, their
// average and the plain mean of the gyros (the baseline every fused result must beat).

#include "analysis/statistics.hpp"
#include "filters/filter_options.hpp"
#include "filters/fusion_filter.hpp"
#include "io/table.hpp"
#include "model/gyro_array.hpp"
#include "model/recording.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// Runs a filter over a whole recording from its current state.
Eigen::VectorXd runFilter(FusionFilter& filter, const Recording& recording);

// The samples of a span, with their time stamps and reference.
Recording slice(const Recording& recording, const SampleSpan& span);

struct FusionReportSpec {
    GyroArrayModel array;
    FilterOptions options;
    ReferenceSignal reference;
    std::vector<double> qOmegas;    // one direct row each
    std::optional<SampleSpan> span; // statistics over this span only (filters run over all)
};

struct FusionReport {
    std::vector<EstimateRow> rows;
    std::vector<std::optional<double>> bandwidthHz; // per row: discrete -3 dB bandwidth
    bool hasReference = false;
    bool differencingIsPlainMean = false; // MODEL.md: equal RRW -> exactly the mean
    std::vector<std::string> notes;       // what the reader should know about the numbers
};

FusionReport fusionReport(const Recording& recording, const FusionReportSpec& spec);

// The report as a table; provenance lines go in its comments.
io::Table fusionTable(const FusionReport& report, const std::string& title,
                      const std::vector<std::string>& provenance);

} // namespace vgyro
