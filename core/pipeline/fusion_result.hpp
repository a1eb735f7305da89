#pragma once
// What one run of the fusion models gives back. Results are immutable once published: the
// GUI holds them through shared pointers to const data and never sees a buffer the worker is
// still writing.

#include "core/analysis/frequency_response.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/pipeline/fusion_request.hpp"
#include "core/pipeline/series_summary.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// One curve of the Bode plot.
struct BodeSeries {
    std::string label;            // "direct q_omega=1e+04", "differencing"
    std::optional<double> qOmega; // direct model only
    bool current = false;         // the request's own q_omega (drawn strong)
    BodeCurve curve;
    std::optional<double> bandwidthHz;
};

// Bounds and min/max envelopes of a result's full-length series, for the time plots: made in
// the worker, so the GUI thread never scans a whole series. Null where the series is null
// (and in live snapshots, whose windows are short).
struct FusionSummaries {
    SeriesSummaryPtr directDps;
    SeriesSummaryPtr differencingDps;
    SeriesSummaryPtr referenceDps;
    SeriesSummaryPtr directErrorDps;
    SeriesSummaryPtr differencingErrorDps;
    SeriesSummaryPtr adaptiveDps;
    SeriesSummaryPtr adaptiveQOmegaDegH;
    SeriesSummaryPtr adaptiveErrorDps;
    std::vector<SeriesSummaryPtr> gyroErrorsDps; // one per gyro
};

struct FusionResult {
    FusionRequest request;
    std::uint64_t generation = 0;
    // Full-length series [deg/s], one value per sample of the recording.
    std::shared_ptr<const Eigen::VectorXd> directDps;
    std::shared_ptr<const Eigen::VectorXd> differencingDps;
    // Null without a reference; the recording's own column when the reference is that
    // column (not a copy). No error estimate - reference is stored (a full-length series
    // each): estimateErrorView and gyroErrorView draw them from these series.
    std::shared_ptr<const Eigen::VectorXd> referenceDps;
    // The adaptive model's estimate and its effective q_omega [deg/h] per sample (float32,
    // see AdaptiveDirectFilter::process); null when the request does not run it.
    std::shared_ptr<const Eigen::VectorXd> adaptiveDps;
    std::shared_ptr<const Eigen::VectorXf> adaptiveQOmegaDegH;
    ReferenceSignal resolvedReference; // FittedSine replaced by the fitted sinusoid
    FusionReport report;               // statistics over request.statisticsSpan
    DirectBandwidth bandwidth;         // of the request's q_omega
    double dcGain = 0.0;               // direct model, docs/model.md closed form
    std::vector<BodeSeries> bode;
    FusionSummaries summaries;
    double elapsedMs = 0.0; // wall time of this run in the worker
    bool fromCache = false; // answered from recent results, not computed for this request
};

using FusionResultPtr = std::shared_ptr<const FusionResult>;

// Gyro `gyro`'s rate - reference [deg/s] over the recording's time stamps, computed as it is
// read (keeps the result alive); empty without a reference.
SeriesView gyroErrorView(const FusionResultPtr& result, int gyro);

enum class FusedModel { Direct, Differencing, Adaptive };

// The model's estimate [deg/s], null when the result has none (the adaptive model not run).
const std::shared_ptr<const Eigen::VectorXd>& estimateOf(const FusionResult& result,
                                                         FusedModel model);

// The model's estimate - reference [deg/s] over the recording's time stamps, computed as it is
// read (the same bits as a stored difference; keeps the result alive); empty without a
// reference or without the estimate.
SeriesView estimateErrorView(const FusionResultPtr& result, FusedModel model);

// The adaptive model's estimate [deg/s] and effective q_omega [deg/h] per sample.
struct AdaptiveSeries {
    Eigen::VectorXd estimateDps;
    Eigen::VectorXf qOmegaDegH; // float32, see AdaptiveDirectFilter::process
};

} // namespace vgyro
