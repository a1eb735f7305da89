#include "core/pipeline/live_computation.hpp"

#include "core/pipeline/fusion_computation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vgyro {

LiveComputation::LiveComputation()
    : history_(kMaxHistorySamples) {}

void LiveComputation::configure(const GyroArrayModel& array, const FilterOptions& options,
                                double qOmega) {
    const std::lock_guard lock(mutex_);
    array_ = std::make_shared<const GyroArrayModel>(array);
    options_ = options;
    qOmega_ = qOmega;
    rebuild_ = true;
}

void LiveComputation::setQOmega(double qOmega) {
    const std::lock_guard lock(mutex_);
    qOmega_ = qOmega;
}

void LiveComputation::setAdaptive(const std::optional<AdaptiveOptions>& adaptive) {
    if (adaptive) {
        validate(*adaptive);
    }
    const std::lock_guard lock(mutex_);
    if (adaptive != adaptive_) {
        adaptive_ = adaptive;
        rebuild_ = true;
    }
}

void LiveComputation::setReference(const ReferenceChoice& reference) {
    const std::lock_guard lock(mutex_);
    if (!(reference == reference_)) {
        reference_ = reference;
        ++displayRevision_;
    }
}

void LiveComputation::setWindowS(double windowS) {
    if (!(windowS > 0.0)) {
        throw std::invalid_argument("live plot window: " + std::to_string(windowS) +
                                    " s is not a time span > 0");
    }
    const std::lock_guard lock(mutex_);
    if (windowS != windowS_) {
        windowS_ = windowS;
        ++displayRevision_;
    }
}

void LiveComputation::refilterHistory() {
    const std::lock_guard lock(mutex_);
    rebuild_ = true;
}

std::optional<LiveShape> LiveComputation::append(const std::vector<LiveBlock>& blocks) {
    const std::lock_guard lock(mutex_);
    const int segmentBefore = history_.segment();
    for (const LiveBlock& block : blocks) {
        history_.append(block);
        received_ += static_cast<std::uint64_t>(block.sampleCount());
    }
    if (history_.segment() != segmentBefore) {
        // A new segment (a board reset, a reopened port): the filters start again on it
        // alone, and the old segment's frame is not shown as if it were the new one's.
        rebuild_ = true;
        frame_ = {};
        framed_.reset();
        statisticsOf_ = nullptr;
        lastFit_.reset();
    }
    if (shape_ || history_.size() < kShapeSamples) {
        return std::nullopt;
    }
    // The sample rate from the device's own time stamps.
    const Recording first = history_.recording(0, kShapeSamples, 1.0);
    std::vector<double> steps(static_cast<std::size_t>(kShapeSamples - 1));
    for (Eigen::Index i = 1; i < kShapeSamples; ++i) {
        steps[static_cast<std::size_t>(i - 1)] = first.timeS(i) - first.timeS(i - 1);
    }
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                     steps.end());
    const double step = steps[steps.size() / 2];
    if (step > 0.0) {
        shape_ = LiveShape{history_.gyroCount(), 1.0 / step};
    }
    return shape_;
}

void LiveComputation::filterPending() {
    // The filters run outside the lock: re-filtering an hour of history takes a second,
    // and the GUI's snapshot must never wait that long.
    for (;;) {
        Recording pending;
        Eigen::Index first = 0;
        std::uint64_t droppedBefore = 0;
        bool rebuild = false;
        double qOmega = 0.0;
        {
            const std::lock_guard lock(mutex_);
            if (!array_ || !shape_) {
                return; // no model yet: the samples wait in the history
            }
            rebuild = rebuild_ || !direct_;
            if (rebuild) {
                direct_ = std::make_unique<DirectFilter>(*array_, qOmega_, options_);
                differencing_ = std::make_unique<DifferencingFilter>(*array_, options_);
                adaptiveFilter_ =
                    adaptive_
                        ? std::make_unique<AdaptiveDirectFilter>(*array_, *adaptive_, options_)
                        : nullptr;
                filteredAdaptive_ = adaptive_;
                directQOmega_ = qOmega_;
                rebuild_ = false;
            }
            qOmega = qOmega_;
            first = rebuild ? 0 : history_.filtered();
            const Eigen::Index count = history_.size() - first;
            if (count <= 0) {
                return;
            }
            pending = history_.recording(first, count, shape_->fsHz);
            droppedBefore = history_.droppedFromFront();
        }
        Eigen::VectorXd direct(pending.sampleCount());
        Eigen::VectorXd differencing(pending.sampleCount());
        std::optional<AdaptiveSeries> adaptive;
        std::optional<LiveQOmegaChange> change;
        try {
            if (directQOmega_ != qOmega) {
                direct_->setQOmega(qOmega); // from this block on
                change = LiveQOmegaChange{pending.timeS[0], directQOmega_};
                directQOmega_ = qOmega;
            }
            direct_->process(pending.ratesDps, direct);
            differencing_->process(pending.ratesDps, differencing);
            if (adaptiveFilter_) {
                adaptive = AdaptiveSeries{Eigen::VectorXd(pending.sampleCount()),
                                          Eigen::VectorXf(pending.sampleCount())};
                adaptiveFilter_->process(pending.ratesDps, adaptive->estimateDps,
                                         adaptive->qOmegaDegH);
            }
        } catch (...) {
            direct_.reset(); // the next call starts over
            throw;
        }
        const std::lock_guard lock(mutex_);
        if (rebuild_) {
            continue; // configured again meanwhile: start over with the new model
        }
        if (rebuild) {
            history_.clearEstimates();
            qOmegaChange_.reset(); // all of the history with one q_omega
        }
        if (change) {
            qOmegaChange_ = change;
        }
        // Samples the history dropped from its front while the filters ran.
        const auto shift = static_cast<Eigen::Index>(history_.droppedFromFront() - droppedBefore);
        const Eigen::Index skip = std::max<Eigen::Index>(0, shift - first);
        const Eigen::Index kept = pending.sampleCount() - skip;
        if (kept > 0) {
            std::optional<AdaptiveSeries> adaptiveKept;
            if (adaptive) {
                adaptiveKept = AdaptiveSeries{adaptive->estimateDps.tail(kept),
                                              adaptive->qOmegaDegH.tail(kept)};
            }
            history_.appendEstimates(direct.tail(kept), differencing.tail(kept),
                                     adaptiveKept ? &*adaptiveKept : nullptr);
            ++filterRuns_;
        }
        if (history_.filtered() >= history_.size()) {
            return;
        }
    }
}

bool LiveComputation::publishFrame(bool refit) {
    FusionResultPtr tail;
    FusionRequest request;
    std::uint64_t revision = 0;
    int columns = 0;
    {
        const std::lock_guard lock(mutex_);
        revision = displayRevision_;
        if (!shape_ || !array_ || framed_ == std::pair{filterRuns_, revision}) {
            return false; // nothing new to show
        }
        tail = history_.tail(windowS_, shape_->fsHz);
        request.array = array_;
        request.options = options_;
        request.reference = reference_;
        columns = plotColumns_;
    }
    if (!tail) {
        return false;
    }
    // The rest outside the lock: the GUI's latestFrame() never waits for the errors.
    auto frame = std::make_shared<FusionResult>(*tail);
    request.recording = frame->request.recording;
    request.qOmega = directQOmega_; // of the newest estimates
    request.adaptive = frame->adaptiveDps ? filteredAdaptive_ : std::nullopt;
    frame->request = std::move(request);
    // A new reference choice or window is fitted at once, not at the next statistics.
    refit = refit || !framed_ || framed_->second != revision;
    try {
        const ReferenceChoice& choice = frame->request.reference;
        attachReference(*frame, referenceFor(choice, *frame->request.recording, refit));
    } catch (const std::invalid_argument&) {
        // A reference column the stream's frames do not carry, a sine that does not fit.
        attachReference(*frame, ReferenceSignal::none());
    }
    framed_ = std::pair{filterRuns_, revision};
    FusionResultPtr samples = std::move(frame);
    LiveFrame published{samples, decimateToColumns(samples, columns)};
    {
        const std::lock_guard lock(mutex_);
        frame_ = std::move(published);
    }
    return true;
}

ReferenceSignal LiveComputation::referenceFor(const ReferenceChoice& choice,
                                              const Recording& window, bool refit) {
    if (std::holds_alternative<ReferenceChoice::FittedSine>(choice.kind)) {
        // A frequency search per frame would cost more than the frame: once a second.
        if (refit || !lastFit_) {
            lastFit_ = resolveReference(choice, window);
        }
        return *lastFit_;
    }
    lastFit_.reset();
    return std::get<ReferenceSignal>(choice.kind);
}

const DirectBandwidth& LiveComputation::bandwidthFor(const FusionRequest& request) {
    if (!bandwidth_ || bandwidth_->array != request.array || bandwidth_->qOmega != request.qOmega) {
        bandwidth_ =
            CachedBandwidth{request.array, request.qOmega,
                            directBandwidth(*request.array, request.qOmega, request.options)};
    }
    return bandwidth_->bandwidth;
}

FusionResultPtr LiveComputation::makeStatistics() {
    publishFrame(true); // of the newest samples
    const FusionResultPtr frame = latestFrame().samples;
    if (!frame || frame == statisticsOf_) {
        return nullptr;
    }
    statisticsOf_ = frame;
    auto result = std::make_shared<FusionResult>(*frame);
    result->bandwidth = bandwidthFor(result->request);
    result->dcGain = directDcGainTheory(*result->request.array, result->request.qOmega);
    result->report = statisticsOf(*result, result->bandwidth);
    return result;
}

void LiveComputation::setPlotColumns(int columns) {
    const std::lock_guard lock(mutex_);
    plotColumns_ = std::max(0, columns);
}

std::optional<LiveQOmegaChange> LiveComputation::qOmegaChangeWithin(const Recording& window) const {
    const std::lock_guard lock(mutex_);
    // A change after the window's last sample (made after the window was) is not in it.
    if (!qOmegaChange_ || window.sampleCount() == 0 || window.timeS[0] >= qOmegaChange_->sinceS ||
        window.timeS[window.sampleCount() - 1] < qOmegaChange_->sinceS) {
        return std::nullopt;
    }
    return qOmegaChange_;
}

LiveFrame LiveComputation::latestFrame() const {
    const std::lock_guard lock(mutex_);
    return frame_;
}

std::optional<LiveShape> LiveComputation::shape() const {
    const std::lock_guard lock(mutex_);
    return shape_;
}

LiveSegment LiveComputation::segment() const {
    const std::lock_guard lock(mutex_);
    return {history_.segment(), history_.previousSegmentEndS()};
}

std::uint64_t LiveComputation::samplesReceived() const {
    const std::lock_guard lock(mutex_);
    return received_;
}

} // namespace vgyro
