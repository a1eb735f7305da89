#pragma once
// The fusion models over a recording, with what a new request leaves valid kept from the
// last one: moving q_omega re-runs the direct model only (the differencing and the adaptive
// model have no q_omega), moving the statistics span re-runs nothing but the statistics. Used from
// one thread at a time (the fusion worker's).

#include "core/pipeline/fusion_result.hpp"

#include <functional>
#include <future>
#include <map>
#include <stdexcept>

namespace vgyro {

// Thrown out of run() when the superseded callback says a newer request is waiting.
class FusionSuperseded : public std::runtime_error {
public:
    FusionSuperseded()
        : std::runtime_error("superseded by a newer request") {}
};

class FusionComputation {
public:
    // Asked between blocks of samples; true abandons the run with FusionSuperseded.
    using Superseded = std::function<bool()>;

    // Throws std::invalid_argument (bad request, recording or reference), FusionSuperseded.
    FusionResultPtr run(const FusionRequest& request, std::uint64_t generation,
                        const Superseded& superseded);

    // Decades of q_omega drawn faintly either side of the current one in the Bode plot.
    static constexpr int kNeighbourDecades = 2;
    static constexpr double kMinQOmega = 1.0; // the slider's range [paper unit]
    static constexpr double kMaxQOmega = 1e10;

private:
    struct DirectResponse {
        BodeCurve curve;
        DirectBandwidth bandwidth;
    };

    void resetFor(const FusionRequest& request);
    // The direct model's estimate for request.qOmega with its summary and, once the statistics
    // base (beside which the reference is made) is ready, its error's summary.
    std::shared_ptr<const Eigen::VectorXd>
    directEstimate(const FusionRequest& request, const Superseded& superseded,
                   const std::shared_future<const FusionReportBuilder*>& statistics);
    const DirectResponse& directResponse(const FusionRequest& request, double qOmega);

    // The reference of this revision: resolved, its values (shared with the statistics) and
    // the summaries of the errors that do not depend on q_omega [deg/s] (the differencing
    // model's once that model has run).
    struct ReferenceSeries {
        ReferenceChoice choice;
        ReferenceSignal resolved;
        std::shared_ptr<const Eigen::VectorXd> valuesDps;
        SeriesSummaryPtr valuesSummary;
        std::vector<SeriesSummaryPtr> gyroErrorSummaries;
        SeriesSummaryPtr differencingErrorSummary;
    };
    // The row of an estimate, kept while the estimate stays (a q_omega move leaves the
    // differencing and the adaptive model).
    struct KeptRow {
        std::shared_ptr<const Eigen::VectorXd> estimateDps;
        EstimateRow row;
    };
    // The statistics that do not depend on the estimates (the gyros' rows), per span, and the
    // rows of the estimates without q_omega.
    struct StatisticsBase {
        ReferenceChoice choice;
        std::optional<SampleSpan> span;
        FusionReportBuilder builder;
        std::optional<KeptRow> differencing;
        std::optional<KeptRow> adaptive;
    };
    // The row of estimateDps, from `kept` when it was made of the same estimate.
    static const EstimateRow& keptRow(std::optional<KeptRow>& kept,
                                      const FusionReportBuilder& builder, const std::string& label,
                                      const std::shared_ptr<const Eigen::VectorXd>& estimateDps);
    const ReferenceSeries& referenceSeries(const FusionRequest& request);
    // The builder shares the reference's values.
    const FusionReportBuilder& statisticsBase(const FusionRequest& request,
                                              const ReferenceSeries& reference);

    std::uint64_t dataRevision_ = 0;
    std::shared_ptr<const Recording> recording_; // of this revision (the builders point into it)
    std::optional<ReferenceSeries> reference_;
    std::optional<StatisticsBase> statistics_;
    bool valid_ = false;
    std::vector<double> bodeFrequenciesHz_;
    std::shared_ptr<const Eigen::VectorXd> differencingDps_;
    SeriesSummaryPtr differencingSummary_;
    BodeCurve differencingBode_;
    double directQOmega_ = 0.0;
    std::shared_ptr<const Eigen::VectorXd> directDps_;
    SeriesSummaryPtr directSummary_;
    std::map<double, DirectResponse> directResponses_; // by q_omega, this revision only
    // The adaptive model of this revision, for its options.
    struct AdaptiveRun {
        AdaptiveOptions options;
        std::shared_ptr<const Eigen::VectorXd> estimateDps;
        std::shared_ptr<const Eigen::VectorXf> qOmegaDegH;
        SeriesSummaryPtr estimateSummary;
        SeriesSummaryPtr qOmegaSummary;
    };
    std::optional<AdaptiveRun> adaptive_;
    // The plot summary of estimate - reference [deg/s] of a current estimate and reference
    // values (a span change reuses it).
    struct EstimateError {
        std::shared_ptr<const Eigen::VectorXd> estimateDps;
        std::shared_ptr<const Eigen::VectorXd> referenceDps;
        SeriesSummaryPtr summary;
    };
    static bool holdsError(const std::optional<EstimateError>& cache,
                           const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
                           const std::shared_ptr<const Eigen::VectorXd>& referenceDps);
    static EstimateError estimateError(const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
                                       const std::shared_ptr<const Eigen::VectorXd>& referenceDps,
                                       const TimeAxis& timeS);
    // The error summary of estimateDps, from cache when it holds that estimate's and reference's.
    static const EstimateError&
    cachedError(std::optional<EstimateError>& cache,
                const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
                const std::shared_ptr<const Eigen::VectorXd>& referenceDps, const TimeAxis& timeS);
    std::optional<EstimateError> directError_;
    std::optional<EstimateError> adaptiveError_;
    // An adaptive run with its error's summary when the reference has values.
    struct AdaptiveOutcome {
        AdaptiveRun run;
        std::optional<EstimateError> error;
    };
    // The adaptive model over the recording, its summaries made as it is written; its error's
    // once the statistics base (beside which the reference is made) is ready.
    AdaptiveOutcome runAdaptive(const FusionRequest& request, const Superseded& superseded,
                                const std::shared_future<const FusionReportBuilder*>& statistics);
};

// The reference as a signal: a FittedSine choice fitted to the recording now. Throws
// std::invalid_argument as fittedSineReference.
ReferenceSignal resolveReference(const ReferenceChoice& choice, const Recording& recording);

// Fills in result.resolvedReference and its values over result's recording (null without
// any). Throws std::invalid_argument as referenceValues.
void attachReference(FusionResult& result, const ReferenceSignal& resolved);

// The statistics of result's estimates over its request's span, with the bandwidth given.
FusionReport statisticsOf(const FusionResult& result, const DirectBandwidth& bandwidth);

// The filter over the whole recording in blocks, asking superseded between them.
Eigen::VectorXd runFilterInBlocks(FusionFilter& filter, const Recording& recording,
                                  const FusionComputation::Superseded& superseded);

} // namespace vgyro
