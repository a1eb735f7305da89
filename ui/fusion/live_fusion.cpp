#include "ui/fusion/live_fusion.hpp"

#include "ui/fusion/background_priority.hpp"
#include "ui/fusion/fusion_computation.hpp"

#include <QMetaObject>
#include <QTimer>
#include <algorithm>

namespace vgyro::ui {

// ------------------------------------------------------------------------------ history

LiveHistory::LiveHistory(Eigen::Index maxSamples)
    : maxSamples_(maxSamples) {}

void LiveHistory::append(const LiveBlock& block) {
    if (gyroCount_ == 0) {
        gyroCount_ = block.gyroCount();
        hasReference_ = block.referenceDps.has_value();
    }
    if (block.gyroCount() != gyroCount_) {
        throw std::invalid_argument("a block of " + std::to_string(block.gyroCount()) +
                                    " gyros in a stream of " + std::to_string(gyroCount_));
    }
    const Eigen::Index k = block.sampleCount();
    timeS_.insert(timeS_.end(), block.timeS.data(), block.timeS.data() + k);
    ratesDps_.insert(ratesDps_.end(), block.ratesDps.data(),
                     block.ratesDps.data() + k * gyroCount_);
    if (hasReference_) {
        const Eigen::VectorXd none = Eigen::VectorXd::Constant(k, std::nan(""));
        const Eigen::VectorXd& reference = block.referenceDps ? *block.referenceDps : none;
        referenceDps_.insert(referenceDps_.end(), reference.data(), reference.data() + k);
    }
    trim();
}

void LiveHistory::appendEstimates(const Eigen::VectorXd& directDps,
                                  const Eigen::VectorXd& differencingDps) {
    directDps_.insert(directDps_.end(), directDps.data(), directDps.data() + directDps.size());
    differencingDps_.insert(differencingDps_.end(), differencingDps.data(),
                            differencingDps.data() + differencingDps.size());
}

void LiveHistory::clearEstimates() {
    directDps_.clear();
    differencingDps_.clear();
}

void LiveHistory::trim() {
    if (size() <= maxSamples_) {
        return;
    }
    // Drop the oldest half at once: amortised O(1) per sample.
    const auto drop = static_cast<std::size_t>(size() - maxSamples_ / 2);
    const auto erase = [](std::vector<double>& v, std::size_t n) {
        v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size())));
    };
    erase(timeS_, drop);
    erase(ratesDps_, drop * static_cast<std::size_t>(gyroCount_));
    erase(referenceDps_, hasReference_ ? drop : 0);
    erase(directDps_, drop);
    erase(differencingDps_, drop);
    dropped_ += drop;
}

Recording LiveHistory::recording(Eigen::Index first, Eigen::Index count, double fsHz) const {
    Recording r;
    r.fsHz = fsHz;
    r.timeS = Eigen::Map<const Eigen::VectorXd>(timeS_.data() + first, count);
    r.ratesDps =
        Eigen::Map<const Eigen::MatrixXd>(ratesDps_.data() + first * gyroCount_, gyroCount_, count);
    if (hasReference_) {
        r.referenceDps = Eigen::Map<const Eigen::VectorXd>(referenceDps_.data() + first, count);
    }
    r.channelNames = Recording::defaultChannelNames(gyroCount_);
    r.provenance = "live stream";
    return r;
}

FusionResultPtr LiveHistory::tail(double windowS, double fsHz) const {
    const Eigen::Index end = filtered();
    if (end < 2) {
        return nullptr;
    }
    const double newest = timeS_[static_cast<std::size_t>(end - 1)];
    const auto firstIt = std::lower_bound(timeS_.begin(), timeS_.begin() + end, newest - windowS);
    const Eigen::Index first = std::min<Eigen::Index>(firstIt - timeS_.begin(), end - 2);
    const Eigen::Index count = end - first;
    auto result = std::make_shared<FusionResult>();
    result->request.recording = std::make_shared<const Recording>(recording(first, count, fsHz));
    result->directDps = std::make_shared<const Eigen::VectorXd>(
        Eigen::Map<const Eigen::VectorXd>(directDps_.data() + first, count));
    result->differencingDps = std::make_shared<const Eigen::VectorXd>(
        Eigen::Map<const Eigen::VectorXd>(differencingDps_.data() + first, count));
    return result;
}

// ------------------------------------------------------------------------------ fusion

LiveFusion::LiveFusion(std::shared_ptr<LiveSource> source, QObject* parent)
    : QObject(parent)
    , source_(std::move(source))
    , worker_(new QObject)
    , history_(kMaxHistorySamples) {
    qRegisterMetaType<vgyro::ui::LiveShape>();
    qRegisterMetaType<vgyro::ui::FusionResultPtr>();
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    // Runs in the worker thread: one pull per batch the source announces.
    connect(source_.get(), &LiveSource::blocksReady, worker_, [this] { pull(); });
    // The timers belong to the worker thread: made there once it runs.
    connect(&thread_, &QThread::started, worker_, [this] {
        runBehindTheGuiThread();
        auto* frames = new QTimer(worker_);
        connect(frames, &QTimer::timeout, worker_, [this] { publishFrame(false); });
        frames->start(kFrameInterval);
        auto* statistics = new QTimer(worker_);
        connect(statistics, &QTimer::timeout, worker_, [this] { publishStatistics(); });
        statistics->start(kStatisticsInterval);
    });
    thread_.setObjectName(QStringLiteral("live fusion"));
    thread_.start();
}

LiveFusion::~LiveFusion() {
    disconnect(source_.get(), nullptr, worker_, nullptr);
    thread_.quit();
    thread_.wait();
}

void LiveFusion::configure(const GyroArrayModel& array, const FilterOptions& options,
                           double qOmega) {
    {
        QMutexLocker lock(&mutex_);
        array_ = std::make_shared<const GyroArrayModel>(array);
        options_ = options;
        qOmega_ = qOmega;
        rebuild_ = true;
    }
    QMetaObject::invokeMethod(
        worker_, [this] { filterPending(); }, Qt::QueuedConnection);
}

void LiveFusion::setQOmega(double qOmega) {
    QMutexLocker lock(&mutex_);
    qOmega_ = qOmega;
}

void LiveFusion::setReference(const ReferenceChoice& reference) {
    QMutexLocker lock(&mutex_);
    if (!(reference == reference_)) {
        reference_ = reference;
        ++displayRevision_;
    }
}

void LiveFusion::setWindowS(double windowS) {
    if (!(windowS > 0.0)) {
        throw std::invalid_argument("live plot window: " + std::to_string(windowS) +
                                    " s is not a time span > 0");
    }
    QMutexLocker lock(&mutex_);
    if (windowS != windowS_) {
        windowS_ = windowS;
        ++displayRevision_;
    }
}

void LiveFusion::refilterHistory() {
    {
        QMutexLocker lock(&mutex_);
        rebuild_ = true;
    }
    QMetaObject::invokeMethod(
        worker_, [this] { filterPending(); }, Qt::QueuedConnection);
}

void LiveFusion::pull() {
    std::vector<LiveBlock> blocks = source_->takeBlocks();
    std::optional<LiveShape> newShape;
    try {
        QMutexLocker lock(&mutex_);
        for (const LiveBlock& block : blocks) {
            history_.append(block);
            received_ += static_cast<std::uint64_t>(block.sampleCount());
        }
        if (!shape_ && history_.size() >= kShapeSamples) {
            // The sample rate from the device's own time stamps.
            const Recording first = history_.recording(0, kShapeSamples, 1.0);
            std::vector<double> steps(static_cast<std::size_t>(kShapeSamples - 1));
            for (Eigen::Index i = 1; i < kShapeSamples; ++i) {
                steps[static_cast<std::size_t>(i - 1)] = first.timeS(i) - first.timeS(i - 1);
            }
            std::nth_element(steps.begin(),
                             steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                             steps.end());
            const double step = steps[steps.size() / 2];
            if (step > 0.0) {
                shape_ = LiveShape{history_.gyroCount(), 1.0 / step};
                newShape = shape_;
            }
        }
    } catch (const std::exception& error) {
        emit failed(QString::fromUtf8(error.what()));
        return;
    }
    if (newShape) {
        emit shapeKnown(*newShape);
    }
    filterPending();
}

void LiveFusion::filterPending() {
    // The filters run outside the lock: re-filtering an hour of history takes a second,
    // and the GUI's snapshot must never wait that long.
    for (;;) {
        Recording pending;
        Eigen::Index first = 0;
        std::uint64_t droppedBefore = 0;
        bool rebuild = false;
        double qOmega = 0.0;
        {
            QMutexLocker lock(&mutex_);
            if (!array_ || !shape_) {
                return; // no model yet: the samples wait in the history
            }
            rebuild = rebuild_ || !direct_;
            if (rebuild) {
                direct_ = std::make_unique<DirectFilter>(*array_, qOmega_, options_);
                differencing_ = std::make_unique<DifferencingFilter>(*array_, options_);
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
        try {
            if (directQOmega_ != qOmega) {
                direct_->setQOmega(qOmega); // from this block on
                directQOmega_ = qOmega;
            }
            direct_->process(pending.ratesDps, direct);
            differencing_->process(pending.ratesDps, differencing);
        } catch (const std::exception& error) {
            direct_.reset();
            emit failed(QString::fromUtf8(error.what()));
            return;
        }
        QMutexLocker lock(&mutex_);
        if (rebuild_) {
            continue; // configured again meanwhile: start over with the new model
        }
        if (rebuild) {
            history_.clearEstimates();
        }
        // Samples the history dropped from its front while the filters ran.
        const auto shift = static_cast<Eigen::Index>(history_.droppedFromFront() - droppedBefore);
        const Eigen::Index skip = std::max<Eigen::Index>(0, shift - first);
        const Eigen::Index kept = pending.sampleCount() - skip;
        if (kept > 0) {
            history_.appendEstimates(direct.tail(kept), differencing.tail(kept));
            ++filterRuns_;
        }
        if (history_.filtered() >= history_.size()) {
            return;
        }
    }
}

void LiveFusion::publishFrame(bool refit) {
    FusionResultPtr tail;
    FusionRequest request;
    std::uint64_t revision = 0;
    int columns = 0;
    {
        QMutexLocker lock(&mutex_);
        revision = displayRevision_;
        if (!shape_ || !array_ || framed_ == std::pair{filterRuns_, revision}) {
            return; // nothing new to show
        }
        tail = history_.tail(windowS_, shape_->fsHz);
        request.array = array_;
        request.options = options_;
        request.reference = reference_;
        columns = plotColumns_;
    }
    if (!tail) {
        return;
    }
    // The rest outside the lock: the GUI's latestFrame() never waits for the errors.
    auto frame = std::make_shared<FusionResult>(*tail);
    request.recording = frame->request.recording;
    request.qOmega = directQOmega_; // of the newest estimates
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
        QMutexLocker lock(&mutex_);
        frame_ = std::move(published);
    }
    emit frameReady();
}

ReferenceSignal LiveFusion::referenceFor(const ReferenceChoice& choice, const Recording& window,
                                         bool refit) {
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

const DirectBandwidth& LiveFusion::bandwidthFor(const FusionRequest& request) {
    if (!bandwidth_ || bandwidth_->array != request.array || bandwidth_->qOmega != request.qOmega) {
        bandwidth_ =
            CachedBandwidth{request.array, request.qOmega,
                            directBandwidth(*request.array, request.qOmega, request.options)};
    }
    return bandwidth_->bandwidth;
}

void LiveFusion::publishStatistics() {
    publishFrame(true); // of the newest samples
    const FusionResultPtr frame = latestFrame().samples;
    if (!frame || frame == statisticsOf_) {
        return;
    }
    statisticsOf_ = frame;
    try {
        auto result = std::make_shared<FusionResult>(*frame);
        result->bandwidth = bandwidthFor(result->request);
        result->dcGain = directDcGainTheory(*result->request.array, result->request.qOmega);
        result->report = statisticsOf(*result, result->bandwidth);
        emit statisticsReady(std::move(result));
    } catch (const std::exception& error) {
        emit failed(QStringLiteral("statistics: %1").arg(QString::fromUtf8(error.what())));
    }
}

void LiveFusion::setPlotColumns(int columns) {
    QMutexLocker lock(&mutex_);
    plotColumns_ = std::max(0, columns);
}

LiveFrame LiveFusion::latestFrame() const {
    QMutexLocker lock(&mutex_);
    return frame_;
}

std::optional<LiveShape> LiveFusion::shape() const {
    QMutexLocker lock(&mutex_);
    return shape_;
}

std::uint64_t LiveFusion::samplesReceived() const {
    QMutexLocker lock(&mutex_);
    return received_;
}

} // namespace vgyro::ui
