#include "ui/live/live_source.hpp"

#include <QStringList>
#include <algorithm>

namespace vgyro::ui {

LiveSource::LiveSource(QObject* parent)
    : QObject(parent) {}

LiveSource::~LiveSource() = default;

std::vector<LiveBlock> LiveSource::takeBlocks() {
    std::vector<LiveBlock> taken;
    const std::lock_guard lock(mutex_);
    taken.reserve(queue_.size());
    for (LiveBlock& block : queue_) {
        taken.push_back(std::move(block));
    }
    queue_.clear();
    queuedSamples_ = 0;
    return taken;
}

LiveCounters LiveSource::counters() const {
    const std::lock_guard lock(mutex_);
    return counters_;
}

LiveActivity LiveSource::activity() const {
    const std::lock_guard lock(mutex_);
    return activity_;
}

LiveSource::State LiveSource::state() const {
    const std::lock_guard lock(mutex_);
    return state_;
}

QString LiveSource::stateMessage() const {
    const std::lock_guard lock(mutex_);
    return stateMessage_;
}

void LiveSource::publish(LiveBlock block) {
    if (block.sampleCount() == 0) {
        return;
    }
    bool becameNonEmpty = false;
    {
        const std::lock_guard lock(mutex_);
        becameNonEmpty = queue_.empty();
        queuedSamples_ += block.sampleCount();
        activity_.segment += static_cast<int>(block.segmentStarts.size());
        if (!block.segmentStarts.empty()) {
            activity_.lastSegmentStart = block.segmentStarts.back();
        }
        activity_.lastDataAt =
            std::max(activity_.lastDataAt.value_or(block.arrival), block.arrival);
        queue_.push_back(std::move(block));
        // The oldest blocks go first; the newest block always stays.
        while (queuedSamples_ > maxQueuedSamples() && queue_.size() > 1) {
            const Eigen::Index discarded = queue_.front().sampleCount();
            queuedSamples_ -= discarded;
            counters_.discardedSamples += static_cast<std::uint64_t>(discarded);
            queue_.pop_front();
        }
    }
    if (becameNonEmpty) {
        Q_EMIT blocksReady();
    }
}

void LiveSource::addCounts(const LiveCounters& increment) {
    const std::lock_guard lock(mutex_);
    counters_.bytes += increment.bytes;
    counters_.frames += increment.frames;
    counters_.badFrames += increment.badFrames;
    counters_.checksumFailures += increment.checksumFailures;
    counters_.droppedSamples += increment.droppedSamples;
    counters_.discardedSamples += increment.discardedSamples;
}

void LiveSource::setState(State state, const QString& message) {
    {
        const std::lock_guard lock(mutex_);
        state_ = state;
        stateMessage_ = message;
        if (state == State::Running) { // "no data" counts from here until a sample comes
            activity_.lastDataAt = LiveActivity::Clock::now();
        }
    }
    Q_EMIT stateChanged(state, message);
}

void LiveSource::reportError(const QString& message) {
    Q_EMIT errorOccurred(message);
}

Eigen::Index LiveSource::queuedSampleCount() const {
    const std::lock_guard lock(mutex_);
    return queuedSamples_;
}

void LiveSource::resetForStart() {
    const std::lock_guard lock(mutex_);
    queue_.clear();
    queuedSamples_ = 0;
    counters_ = LiveCounters{};
    activity_ = LiveActivity{};
}

QString portBackNote(double gapS, int segment) {
    return QStringLiteral("port back after %1 s: new segment %2")
        .arg(gapS, 0, 'g', 10)
        .arg(segment);
}

QString segmentNote(const LiveActivity& activity) {
    if (activity.segment <= 1) {
        return {};
    }
    const LiveSegmentStart& start = activity.lastSegmentStart;
    if (start.cause == SegmentCause::PortReopened) {
        return portBackNote(start.gapS, activity.segment);
    }
    const QString at =
        std::isnan(start.resetAfterS)
            ? QStringLiteral("board reset")
            : QStringLiteral("board reset at %1 s").arg(start.resetAfterS, 0, 'g', 10);
    return QStringLiteral("%1: new segment %2").arg(at).arg(activity.segment);
}

QString liveStreamNotes(const LiveActivity& activity, LiveSource::State state,
                        const QString& stateMessage, LiveActivity::Clock::time_point now) {
    QStringList notes;
    if (state == LiveSource::State::Running && activity.lastDataAt) {
        const double silentS = std::chrono::duration<double>(now - *activity.lastDataAt).count();
        if (silentS >= kNoDataNoteS) {
            notes << QStringLiteral("no data for %1 s").arg(static_cast<long long>(silentS));
        }
    }
    if (const QString segment = segmentNote(activity);
        !segment.isEmpty() && !stateMessage.contains(segment)) {
        notes << segment;
    }
    return notes.join(QStringLiteral("; "));
}

} // namespace vgyro::ui
