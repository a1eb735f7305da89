#pragma once
// The replay thread's half of ReplayLiveSource: reads the file as a sequence of blocks
// (ReplayFeed) and releases their samples by time stamp at each timer tick.

#include "ui/live/replay_live_source.hpp"

#include <QObject>
#include <QTimer>
#include <chrono>
#include <memory>
#include <optional>

namespace vgyro::ui {

// The samples of a replayed file, block after block.
class ReplayFeed {
public:
    virtual ~ReplayFeed() = default;
    // The next samples, or nullopt at the end of the file. Throws std::runtime_error when
    // the file cannot be read.
    virtual std::optional<LiveBlock> next() = 0;
    // What the counters grew by since the last call.
    virtual LiveCounters takeCountIncrements() = 0;
};

class ReplayWorker : public QObject {
    Q_OBJECT

public:
    ReplayWorker(ReplayLiveSource& source, ReplaySettings settings);
    ~ReplayWorker() override;
    ReplayWorker(const ReplayWorker&) = delete;
    ReplayWorker& operator=(const ReplayWorker&) = delete;

    // Opens the file and starts the timer; reports the outcome as a state change.
    void begin();

private:
    void tick();
    // Publishes the samples up to timeLimitS (at most maxSamples); false at the file's end.
    bool release(double timeLimitS, Eigen::Index maxSamples);
    void finish();

    ReplayLiveSource& source_;
    ReplaySettings settings_;
    std::unique_ptr<ReplayFeed> feed_;
    LiveBlock current_;
    Eigen::Index position_ = 0; // next sample of current_
    std::optional<double> firstTimeS_;
    std::uint64_t samplesReleased_ = 0;
    std::uint64_t samplesCounted_ = 0; // of samplesReleased_, in the frame counter
    std::chrono::steady_clock::time_point startedAt_;
    QTimer timer_;
};

} // namespace vgyro::ui
