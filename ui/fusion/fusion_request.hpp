#pragma once
// What one run of both fusion models needs, and what it gives back. Results are immutable
// once published: the GUI holds them through shared pointers to const data and never sees
// a buffer the worker is still writing.

#include "core/analysis/frequency_response.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/analysis/statistics.hpp"
#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"
#include "ui/plots/series_summary.hpp"

#include <QMetaType>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

namespace vgyro::ui {

// How the true rate is known. FittedSine is resolved in the worker (the frequency search
// costs tens of milliseconds on long recordings).
struct ReferenceChoice {
    struct FittedSine {
        double minFrequencyHz = 0.0;
        double maxFrequencyHz = 0.0;
        bool operator==(const FittedSine&) const = default;
    };
    std::variant<ReferenceSignal, FittedSine> kind = ReferenceSignal::none();
    bool operator==(const ReferenceChoice&) const = default;
};

struct FusionRequest {
    std::shared_ptr<const Recording> recording;
    std::shared_ptr<const GyroArrayModel> array;
    FilterOptions options;
    ReferenceChoice reference;
    double qOmega = 1e4; // direct model's tuning parameter [paper unit, "deg/h"]
    // Statistics over this span only (the zoomed view); the filters always run over all.
    std::optional<SampleSpan> statisticsSpan;
    // Changes whenever recording, array or options change: the worker keeps the filter
    // outputs of the current revision and re-runs only what a new request invalidates.
    std::uint64_t dataRevision = 0;
};

// One curve of the Bode plot.
struct BodeSeries {
    QString label;                // "direct q=1e+04", "differencing"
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
    std::vector<SeriesSummaryPtr> gyroErrorsDps; // one per gyro
};

struct FusionResult {
    FusionRequest request;
    std::uint64_t generation = 0;
    // Full-length series [deg/s], one value per sample of the recording.
    std::shared_ptr<const Eigen::VectorXd> directDps;
    std::shared_ptr<const Eigen::VectorXd> differencingDps;
    std::shared_ptr<const Eigen::VectorXd> referenceDps; // null without a reference
    // estimate - reference [deg/s]; null without a reference. gyroErrorsDps is N x K.
    std::shared_ptr<const Eigen::VectorXd> directErrorDps;
    std::shared_ptr<const Eigen::VectorXd> differencingErrorDps;
    std::shared_ptr<const Eigen::MatrixXd> gyroErrorsDps;
    ReferenceSignal resolvedReference; // FittedSine replaced by the fitted sinusoid
    FusionReport report;               // statistics over request.statisticsSpan
    DirectBandwidth bandwidth;         // of the request's q_omega
    double dcGain = 0.0;               // direct model, MODEL.md closed form
    std::vector<BodeSeries> bode;
    FusionSummaries summaries;
    double elapsedMs = 0.0; // wall time of this run in the worker
};

using FusionResultPtr = std::shared_ptr<const FusionResult>;

} // namespace vgyro::ui

Q_DECLARE_METATYPE(vgyro::ui::FusionResultPtr)
