#pragma once
// The interface the GUI consumes for live data: a serial port, or a replay of a recorded
// file. A source works in its own thread and collects the samples it decodes into blocks;
// the GUI pulls them with takeBlocks() at its display tick (never one signal per frame),
// or reacts to blocksReady(), which is emitted at most once until the next takeBlocks().
//
// Usage (GUI thread):
//     connect(source, &LiveSource::blocksReady, worker, &Worker::pull);
//     connect(source, &LiveSource::stateChanged, statusBar, ...);
//     source->start();
//     ... at each tick: for (LiveBlock& block : source->takeBlocks()) { ... }
//     source->stop();
// start() and stop() belong to the thread that owns the source (the GUI thread); every
// other public function may be called from any thread (e.g. the fusion worker's).

#include "core/pipeline/live_block.hpp"

#include <QObject>
#include <QString>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace vgyro::ui {

// Running totals since start(); they only grow.
struct LiveCounters {
    std::uint64_t bytes = 0;            // bytes read from the port or file
    std::uint64_t frames = 0;           // frames decoded into samples
    std::uint64_t badFrames = 0;        // frames rejected (malformed, wrong field count, ...)
    std::uint64_t checksumFailures = 0; // binary frames whose checksum did not match
    std::uint64_t droppedSamples = 0;   // samples missing according to the frame counter
    // Samples thrown away because nobody called takeBlocks() for a long time (the queue
    // holds at most maxQueuedSamples()).
    std::uint64_t discardedSamples = 0;
};

// How the stream has been flowing, for the status line.
struct LiveActivity {
    using Clock = std::chrono::steady_clock;
    int segment = 1; // 1 until the first board reset or reopened port, then 2, 3, ...
    // How the newest segment began (from segment 2 on; its sample is within its block).
    LiveSegmentStart lastSegmentStart;
    // When the newest sample arrived, or when the source last began running if later.
    std::optional<Clock::time_point> lastDataAt;
};

class LiveSource : public QObject {
    Q_OBJECT

public:
    enum class State {
        Idle,         // not started, or stopped
        Connecting,   // opening the port or file
        Running,      // data is flowing (or may flow)
        Reconnecting, // the device went away; waiting for it to come back
        Finished,     // a replay reached the end of its file
        Failed,       // stopped by an error (the message says which)
    };
    Q_ENUM(State)

    explicit LiveSource(QObject* parent = nullptr);
    ~LiveSource() override;
    LiveSource(const LiveSource&) = delete;
    LiveSource& operator=(const LiveSource&) = delete;

    // Opens the port or file and starts delivering. Returns at once; the outcome arrives
    // as stateChanged. Calling start() on a running source does nothing.
    virtual void start() = 0;
    // Stops and closes the port or file; blocks queued so far can still be taken. Returns
    // when the source's thread has finished with the device (and recording files).
    virtual void stop() = 0;
    // What the source reads, e.g. "serial /dev/ttyUSB0 at 921600 Bd" or "replay run1.bin".
    virtual QString description() const = 0;

    // All blocks that arrived since the previous call, oldest first.
    std::vector<LiveBlock> takeBlocks();
    LiveCounters counters() const;
    LiveActivity activity() const;
    State state() const;
    // The last state message ("" when none).
    QString stateMessage() const;

    // The queue keeps at most this many samples for takeBlocks(): 60 s at 10 kHz.
    static constexpr Eigen::Index maxQueuedSamples() { return 600000; }

Q_SIGNALS:
    // New blocks are waiting. Emitted once when the queue becomes non-empty, not again
    // until takeBlocks() has emptied it, so a slow consumer never floods its event queue.
    void blocksReady();
    // Every state change, with a message in plain words ("port /dev/ttyUSB0 is busy: ...").
    void stateChanged(vgyro::ui::LiveSource::State state, const QString& message);
    // Problems that do not stop the data (a recording file that cannot be written, ...).
    void errorOccurred(const QString& message);

protected:
    // For the source's thread.
    void publish(LiveBlock block);
    void addCounts(const LiveCounters& increment);
    void setState(State state, const QString& message);
    void reportError(const QString& message);
    // Samples queued and not yet taken; a replay at full speed waits while this is large.
    Eigen::Index queuedSampleCount() const;
    // Clears counters and queue for a new start().
    void resetForStart();

private:
    mutable std::mutex mutex_;
    std::deque<LiveBlock> queue_;
    Eigen::Index queuedSamples_ = 0;
    LiveCounters counters_;
    LiveActivity activity_;
    State state_ = State::Idle;
    QString stateMessage_;
};

// Status notes on the stream, "" when it flows normally: "no data for N s" (whole seconds,
// from kNoDataNoteS on) while running without samples, and segmentNote() unless
// stateMessage says it already (a reconnect's does); joined by "; ".
QString liveStreamNotes(const LiveActivity& activity, LiveSource::State state,
                        const QString& stateMessage, LiveActivity::Clock::time_point now);
// How the newest segment began: "board reset at 12.345 s: new segment 2" or "port back
// after 4.2 s: new segment 3"; "" in segment 1.
QString segmentNote(const LiveActivity& activity);
// "port back after 4.2 s: new segment 3".
QString portBackNote(double gapS, int segment);
// A pause shorter than this is the stream's own rhythm, not a stop [s].
inline constexpr double kNoDataNoteS = 2.0;

} // namespace vgyro::ui
