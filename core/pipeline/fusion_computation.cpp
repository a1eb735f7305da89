#include "core/pipeline/fusion_computation.hpp"

#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/model/huge_pages.hpp"
#include "core/pipeline/background_priority.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <future>
#include <mutex>
#include <sstream>
#include <tuple>
#include <utility>

namespace vgyro {

namespace {

// Samples per block between two superseded checks: about a millisecond of filtering.
constexpr Eigen::Index kBlockSamples = 1 << 14;
constexpr int kBodePointsPerDecade = 40;
constexpr double kBodeMinHz = 1e-4;

std::string directLabel(double qOmega) {
    std::ostringstream label;
    label.precision(4);
    label << "direct q_omega=" << qOmega;
    return label.str();
}

// The plot summary of estimate - reference, computed as it is read (the error is not stored).
SeriesSummaryPtr errorSummary(const TimeAxis& timeS, const Eigen::VectorXd& estimateDps,
                              const Eigen::VectorXd& referenceDps) {
    return summarize(SeriesView{nullptr, timeS.ref(), estimateDps.data(), estimateDps.size(), 1,
                                referenceDps.data()});
}

// Calls step(first, count) for consecutive blocks of the recording's samples, asking
// superseded before each.
void forEachBlock(const Recording& recording, const FusionComputation::Superseded& superseded,
                  const auto& step) {
    for (Eigen::Index first = 0; first < recording.sampleCount(); first += kBlockSamples) {
        if (superseded && superseded()) {
            throw FusionSuperseded();
        }
        step(first, std::min(kBlockSamples, recording.sampleCount() - first));
    }
}

// The filter's output in estimate block by block, telling written(end) after each block.
void writeInBlocks(FusionFilter& filter, const Recording& recording,
                   const FusionComputation::Superseded& superseded, Eigen::VectorXd& estimate,
                   const auto& written) {
    forEachBlock(recording, superseded, [&](Eigen::Index first, Eigen::Index count) {
        filter.process(recording.ratesDps.middleCols(first, count), estimate.segment(first, count));
        written(first + count);
    });
}

// How far a writer (a filter's thread) has written a series, for a thread that follows it.
class WrittenEnd {
public:
    void publish(Eigen::Index end) {
        {
            const std::lock_guard lock(mutex_);
            end_ = end;
        }
        changed_.notify_all();
    }
    void close() {
        {
            const std::lock_guard lock(mutex_);
            closed_ = true;
        }
        changed_.notify_all();
    }
    // The end once beyond `known`, or -1 when the writer closed without going further.
    Eigen::Index after(Eigen::Index known) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return end_ > known || closed_; });
        return end_ > known ? end_ : -1;
    }

private:
    std::mutex mutex_;
    std::condition_variable changed_;
    Eigen::Index end_ = 0;
    bool closed_ = false;
};

// Closes `written` when the writer leaves, before a follower's future waits for it.
struct CloseOnExit {
    WrittenEnd& written;
    ~CloseOnExit() { written.close(); }
};

// The summaries of views over series a writer fills block by block (every end it publishes
// but the last a multiple of the envelope's bin), each extended as the blocks come: they are
// ready right after the writer, with the bins and bits of summarising the whole series.
std::vector<SeriesSummaryPtr> summariesFollowing(WrittenEnd& written,
                                                 const std::vector<SeriesView>& views) {
    std::vector<SummaryBuilder> builders(views.begin(), views.end());
    for (Eigen::Index end = 0; (end = written.after(builders.front().end())) >= 0;) {
        for (SummaryBuilder& builder : builders) {
            builder.extend(end);
        }
    }
    std::vector<SeriesSummaryPtr> summaries;
    for (SummaryBuilder& builder : builders) {
        summaries.push_back(builder.take());
    }
    return summaries;
}

// Each gyro's rate - reference summarised as it is computed, never stored.
std::vector<SeriesSummaryPtr> gyroErrorSummaries(const Recording& recording,
                                                 const Eigen::VectorXd& referenceDps) {
    std::vector<SeriesSummaryPtr> summaries;
    for (int gyro = 0; gyro < recording.gyroCount(); ++gyro) {
        summaries.push_back(summarize(
            SeriesView{nullptr, recording.timeS.ref(), recording.ratesDps.data() + gyro,
                       recording.sampleCount(), recording.gyroCount(), referenceDps.data()}));
    }
    return summaries;
}

} // namespace

ReferenceSignal resolveReference(const ReferenceChoice& choice, const Recording& recording) {
    if (const auto* fitted = std::get_if<ReferenceChoice::FittedSine>(&choice.kind)) {
        return fittedSineReference(recording, fitted->minFrequencyHz, fitted->maxFrequencyHz);
    }
    return std::get<ReferenceSignal>(choice.kind);
}

void attachReference(FusionResult& result, const ReferenceSignal& resolved) {
    result.resolvedReference = resolved;
    result.referenceDps = sharedReferenceValues(resolved, result.request.recording);
}

FusionReport statisticsOf(const FusionResult& result, const DirectBandwidth& bandwidth) {
    const FusionRequest& request = result.request;
    FusionReportBuilder builder(*request.recording, result.resolvedReference,
                                request.statisticsSpan, result.referenceDps);
    builder.addDirect(request.qOmega, *result.directDps, bandwidth);
    builder.addDifferencing(*result.differencingDps);
    if (result.adaptiveDps) {
        builder.addAdaptive(*result.adaptiveDps);
    }
    return builder.finish(*request.array);
}

Eigen::VectorXd runFilterInBlocks(FusionFilter& filter, const Recording& recording,
                                  const FusionComputation::Superseded& superseded) {
    Eigen::VectorXd estimate = hugePagedVector(recording.sampleCount());
    writeInBlocks(filter, recording, superseded, estimate, [](Eigen::Index) {});
    return estimate;
}

FusionComputation::AdaptiveOutcome
FusionComputation::runAdaptive(const FusionRequest& request, const Superseded& superseded,
                               const std::shared_future<const FusionReportBuilder*>& statistics) {
    const Recording& recording = *request.recording;
    const Eigen::Index samples = recording.sampleCount();
    auto estimate = std::make_shared<Eigen::VectorXd>(hugePagedVector(samples));
    auto qOmega = std::make_shared<Eigen::VectorXf>(hugePagedFloatVector(samples));
    // The plot summaries of both series and of the estimate's error follow the filter on a
    // thread of their own, as the direct model's do: the bank is the longest chain of a new
    // revision, and they are ready right after it.
    WrittenEnd written;
    std::future<AdaptiveOutcome> summaries = std::async(std::launch::async, [&] {
        runBehindTheGuiThread();
        statistics.wait(); // the reference's values are made beside the statistics base
        const std::shared_ptr<const Eigen::VectorXd> referenceDps =
            reference_ ? reference_->valuesDps : nullptr;
        const AxisRef timeS = recording.timeS.ref();
        std::vector<SeriesView> views{
            SeriesView{nullptr, timeS, estimate->data(), samples, 1},
            SeriesView::ofFloats(nullptr, timeS, qOmega->data(), samples)};
        if (referenceDps) {
            views.push_back(
                SeriesView{nullptr, timeS, estimate->data(), samples, 1, referenceDps->data()});
        }
        const std::vector<SeriesSummaryPtr> made = summariesFollowing(written, views);
        AdaptiveOutcome outcome{{*request.adaptive, estimate, qOmega, made[0], made[1]},
                                std::nullopt};
        if (referenceDps) {
            outcome.error = EstimateError{estimate, referenceDps, made[2]};
        }
        return outcome;
    });
    const CloseOnExit closeOnExit{written};
    AdaptiveDirectFilter filter(*request.array, *request.adaptive, request.options);
    forEachBlock(recording, superseded, [&](Eigen::Index first, Eigen::Index count) {
        filter.process(recording.ratesDps.middleCols(first, count), estimate->segment(first, count),
                       qOmega->segment(first, count));
        written.publish(first + count);
    });
    written.close();
    return summaries.get();
}

bool FusionComputation::holdsError(const std::optional<EstimateError>& cache,
                                   const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
                                   const std::shared_ptr<const Eigen::VectorXd>& referenceDps) {
    return cache && cache->estimateDps == estimateDps && cache->referenceDps == referenceDps;
}

FusionComputation::EstimateError
FusionComputation::estimateError(const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
                                 const std::shared_ptr<const Eigen::VectorXd>& referenceDps,
                                 const TimeAxis& timeS) {
    return EstimateError{estimateDps, referenceDps,
                         errorSummary(timeS, *estimateDps, *referenceDps)};
}

const FusionComputation::EstimateError& FusionComputation::cachedError(
    std::optional<EstimateError>& cache, const std::shared_ptr<const Eigen::VectorXd>& estimateDps,
    const std::shared_ptr<const Eigen::VectorXd>& referenceDps, const TimeAxis& timeS) {
    if (!holdsError(cache, estimateDps, referenceDps)) {
        cache = estimateError(estimateDps, referenceDps, timeS);
    }
    return *cache;
}

void FusionComputation::resetFor(const FusionRequest& request) {
    if (valid_ && request.dataRevision == dataRevision_ && request.recording == recording_) {
        return;
    }
    valid_ = false;
    const Recording& recording = *request.recording;
    recording.validate(); // once per revision: it reads every sample
    if (recording.gyroCount() != request.array->gyroCount()) {
        throw std::invalid_argument("the recording has " + std::to_string(recording.gyroCount()) +
                                    " gyros, the array model " +
                                    std::to_string(request.array->gyroCount()));
    }
    recording_ = request.recording;
    reference_.reset();
    statistics_.reset();
    directDps_.reset();
    directResponses_.clear();
    directError_.reset();
    differencingDps_.reset();
    adaptive_.reset();
    adaptiveError_.reset();
    dataRevision_ = request.dataRevision;
    bodeFrequenciesHz_ =
        logSpacedFrequencies(kBodeMinHz, 0.5 * request.array->fsHz(), kBodePointsPerDecade);
    try {
        differencingBode_ =
            bode(discreteDifferencingResponse(*request.array, request.options), bodeFrequenciesHz_);
    } catch (const std::runtime_error&) {
        differencingBode_ = {}; // the gain did not converge: no curve
    }
    valid_ = true;
}

std::shared_ptr<const Eigen::VectorXd> FusionComputation::directEstimate(
    const FusionRequest& request, const Superseded& superseded,
    const std::shared_future<const FusionReportBuilder*>& statistics) {
    if (directDps_ && directQOmega_ == request.qOmega) {
        return directDps_;
    }
    const Recording& recording = *request.recording;
    auto estimate = std::make_shared<Eigen::VectorXd>(hugePagedVector(recording.sampleCount()));
    // The plot summaries of the estimate and of its error follow the filter block by block on
    // a thread of their own (the second core), so they are ready right after it.
    struct Summaries {
        SeriesSummaryPtr estimate;
        std::shared_ptr<const Eigen::VectorXd> referenceDps;
        SeriesSummaryPtr error;
    };
    WrittenEnd written;
    std::future<Summaries> summaries = std::async(std::launch::async, [&] {
        runBehindTheGuiThread();
        statistics.wait(); // the reference's values are made beside the statistics base
        Summaries made{nullptr, reference_ ? reference_->valuesDps : nullptr, nullptr};
        const SeriesView view{nullptr, recording.timeS.ref(), estimate->data(), estimate->size(),
                              1};
        std::vector<SeriesView> views{view};
        if (made.referenceDps) {
            views.push_back(
                SeriesView{nullptr, view.x, view.y, view.count, 1, made.referenceDps->data()});
        }
        const std::vector<SeriesSummaryPtr> summarised = summariesFollowing(written, views);
        made.estimate = summarised[0];
        made.error = made.referenceDps ? summarised[1] : nullptr;
        return made;
    });
    const CloseOnExit closeOnExit{written};

    DirectFilter direct(*request.array, request.qOmega, request.options);
    writeInBlocks(direct, recording, superseded, *estimate,
                  [&written](Eigen::Index end) { written.publish(end); });
    written.close();
    Summaries made = summaries.get();
    directDps_ = std::move(estimate);
    directQOmega_ = request.qOmega;
    directSummary_ = std::move(made.estimate);
    directError_.reset();
    if (made.error) {
        directError_ = EstimateError{directDps_, made.referenceDps, std::move(made.error)};
    }
    return directDps_;
}

const FusionComputation::ReferenceSeries&
FusionComputation::referenceSeries(const FusionRequest& request) {
    if (!reference_ || !(reference_->choice == request.reference)) {
        ReferenceSeries series{request.reference,
                               resolveReference(request.reference, *recording_),
                               nullptr,
                               nullptr,
                               {},
                               nullptr};
        series.valuesDps = sharedReferenceValues(series.resolved, recording_);
        if (series.valuesDps) {
            series.valuesSummary = summarize(recording_->timeS, *series.valuesDps);
            series.gyroErrorSummaries = gyroErrorSummaries(*recording_, *series.valuesDps);
        }
        reference_ = std::move(series);
    }
    return *reference_;
}

const FusionReportBuilder& FusionComputation::statisticsBase(const FusionRequest& request,
                                                             const ReferenceSeries& reference) {
    if (!statistics_ || !(statistics_->choice == request.reference) ||
        statistics_->span != request.statisticsSpan) {
        statistics_.reset();
        statistics_.emplace(
            StatisticsBase{request.reference, request.statisticsSpan,
                           FusionReportBuilder(*recording_, reference.resolved,
                                               request.statisticsSpan, reference.valuesDps),
                           std::nullopt, std::nullopt});
    }
    return statistics_->builder;
}

const EstimateRow&
FusionComputation::keptRow(std::optional<KeptRow>& kept, const FusionReportBuilder& builder,
                           const std::string& label,
                           const std::shared_ptr<const Eigen::VectorXd>& estimateDps) {
    if (!kept || kept->estimateDps != estimateDps) {
        kept = KeptRow{estimateDps, builder.describe(label, std::nullopt, *estimateDps)};
    }
    return kept->row;
}

const FusionComputation::DirectResponse&
FusionComputation::directResponse(const FusionRequest& request, double qOmega) {
    auto found = directResponses_.find(qOmega);
    if (found == directResponses_.end()) {
        DirectResponse response;
        try {
            const DiscreteResponse discrete =
                discreteDirectResponse(*request.array, qOmega, request.options);
            response.curve = bode(discrete, bodeFrequenciesHz_);
            response.bandwidth = {bandwidthHz(discrete), true};
        } catch (const std::runtime_error&) {
            // The gain did not converge within the sample budget: no curve, no figure.
            response.bandwidth = {std::nullopt, false};
        }
        found = directResponses_.emplace(qOmega, std::move(response)).first;
    }
    return found->second;
}

FusionResultPtr FusionComputation::run(const FusionRequest& request, std::uint64_t generation,
                                       const Superseded& superseded) {
    const auto start = std::chrono::steady_clock::now();
    if (!request.recording || !request.array) {
        throw std::invalid_argument("no recording or no array model");
    }
    const Recording& recording = *request.recording;
    validateQOmega(request.qOmega);
    validate(request.options);
    if (request.adaptive) {
        validate(*request.adaptive);
    }
    resetFor(request);

    auto result = std::make_shared<FusionResult>();
    result->request = request;
    result->generation = generation;
    // The reference's series and the gyros' statistics need no estimate: made on a thread of
    // their own while the models run (it alone touches reference_ and statistics_ until get()).
    const std::shared_future<const FusionReportBuilder*> statistics =
        std::async(std::launch::async, [this, &request] {
            runBehindTheGuiThread();
            return &statisticsBase(request, referenceSeries(request));
        });
    // A new revision needs every model: the differencing and the adaptive one run on threads
    // of their own meanwhile (a future's destructor waits for it if another model throws).
    std::future<AdaptiveOutcome> adaptive;
    if (request.adaptive && !(adaptive_ && adaptive_->options == *request.adaptive)) {
        adaptive = std::async(std::launch::async, [this, &request, &superseded, &statistics] {
            runBehindTheGuiThread();
            return runAdaptive(request, superseded, statistics);
        });
    }
    using SummarisedSeries = std::pair<std::shared_ptr<const Eigen::VectorXd>, SeriesSummaryPtr>;
    std::future<SummarisedSeries> differencing;
    if (!differencingDps_) {
        differencing = std::async(std::launch::async, [&request, &superseded] {
            runBehindTheGuiThread();
            DifferencingFilter filter(*request.array, request.options);
            auto estimate = std::make_shared<const Eigen::VectorXd>(
                runFilterInBlocks(filter, *request.recording, superseded));
            SeriesSummaryPtr summary = summarize(request.recording->timeS, *estimate);
            return SummarisedSeries{std::move(estimate), std::move(summary)};
        });
    }
    result->directDps = directEstimate(request, superseded, statistics);
    if (differencing.valid()) {
        std::tie(differencingDps_, differencingSummary_) = differencing.get();
    }
    if (adaptive.valid()) {
        AdaptiveOutcome outcome = adaptive.get();
        adaptive_ = std::move(outcome.run);
        adaptiveError_ = std::move(outcome.error);
    }
    result->differencingDps = differencingDps_;
    result->summaries.differencingDps = differencingSummary_;
    if (request.adaptive) {
        result->adaptiveDps = adaptive_->estimateDps;
        result->adaptiveQOmegaDegH = adaptive_->qOmegaDegH;
        result->summaries.adaptiveDps = adaptive_->estimateSummary;
        result->summaries.adaptiveQOmegaDegH = adaptive_->qOmegaSummary;
    }

    const FusionReportBuilder& base = *statistics.get();
    ReferenceSeries& reference = *reference_;
    result->resolvedReference = reference.resolved;
    // The estimates' rows and the direct model's error summary on threads of their own (they
    // only read the base, the estimates and the reference) while this one makes the direct
    // estimate's summary, the other error summaries and the Bode curves: each is a pass over
    // every sample. A future's destructor waits for it if this thread throws.
    std::future<EstimateRow> directRow =
        std::async(std::launch::async, [&base, &request, directDps = result->directDps] {
            runBehindTheGuiThread();
            return base.describe("direct", request.qOmega, *directDps);
        });
    std::future<void> keptRows = std::async(std::launch::async, [this, &base, &result] {
        runBehindTheGuiThread();
        keptRow(statistics_->differencing, base, "differencing", result->differencingDps);
        if (result->adaptiveDps) {
            keptRow(statistics_->adaptive, base, "adaptive", result->adaptiveDps);
        }
    });
    std::future<EstimateError> directError;
    if (reference.valuesDps && !holdsError(directError_, result->directDps, reference.valuesDps)) {
        directError =
            std::async(std::launch::async, [&recording, &reference, directDps = result->directDps] {
                runBehindTheGuiThread();
                return estimateError(directDps, reference.valuesDps, recording.timeS);
            });
    }
    result->summaries.directDps = directSummary_;
    if (reference.valuesDps) {
        if (!reference.differencingErrorSummary) {
            reference.differencingErrorSummary =
                errorSummary(recording.timeS, *differencingDps_, *reference.valuesDps);
        }
        result->referenceDps = reference.valuesDps;
        result->summaries.referenceDps = reference.valuesSummary;
        result->summaries.gyroErrorsDps = reference.gyroErrorSummaries;
        result->summaries.differencingErrorDps = reference.differencingErrorSummary;
        if (directError.valid()) {
            directError_ = directError.get();
        }
        result->summaries.directErrorDps = directError_->summary;
        if (result->adaptiveDps) {
            result->summaries.adaptiveErrorDps = cachedError(adaptiveError_, result->adaptiveDps,
                                                             reference.valuesDps, recording.timeS)
                                                     .summary;
        }
    }

    const DirectResponse& current = directResponse(request, request.qOmega);
    result->bandwidth = current.bandwidth;
    result->dcGain = directDcGainTheory(*request.array, request.qOmega);

    for (int decade = -kNeighbourDecades; decade <= kNeighbourDecades; ++decade) {
        const double q = request.qOmega * std::pow(10.0, decade);
        if (q < kMinQOmega || q > kMaxQOmega) {
            continue;
        }
        if (superseded && superseded()) {
            throw FusionSuperseded();
        }
        const DirectResponse& response = directResponse(request, q);
        if (!response.curve.frequencyHz.empty()) {
            result->bode.push_back(
                {directLabel(q), q, decade == 0, response.curve, response.bandwidth.hz});
        }
    }
    if (!differencingBode_.frequencyHz.empty()) {
        result->bode.push_back(
            {"differencing", std::nullopt, false, differencingBode_, std::nullopt});
    }

    FusionReportBuilder builder = base;
    builder.addDirect(directRow.get(), result->bandwidth);
    keptRows.get();
    builder.addDifferencing(statistics_->differencing->row);
    if (result->adaptiveDps) {
        builder.addAdaptive(statistics_->adaptive->row);
    }
    result->report = builder.finish(*request.array);
    result->elapsedMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

} // namespace vgyro
