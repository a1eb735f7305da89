#include "ui/live/live_source.hpp"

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
}

} // namespace vgyro::ui
