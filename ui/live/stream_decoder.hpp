#pragma once
// The byte-to-block stage shared by the serial port and the raw-capture replay: a
// FrameParser plus the time axis of the samples. Bytes go in as they arrive; the
// samples they complete wait here until the owner takes them as one LiveBlock.

#include "core/stream/frame_format.hpp"
#include "core/stream/frame_parser.hpp"
#include "core/stream/sample_block.hpp"
#include "ui/live/live_source.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vgyro::ui {

// Where LiveBlock::timeS comes from, chosen from what the stream offers.
enum class TimeBase {
    DeviceTime,  // the frames' own time field [s]
    SampleIndex, // sample index / nominal fs: a regular axis, dropped samples leave gaps
    Arrival,     // seconds since the decoder started, spread evenly over each read
};

class StreamDecoder {
public:
    using Clock = std::chrono::steady_clock;

    // DeviceTime when the format has a time field, else SampleIndex when nominalFsHz > 0,
    // else Arrival (counted from start). Throws FrameFormatError for an invalid
    // format and std::invalid_argument for a negative or non-finite nominalFsHz.
    StreamDecoder(const FrameFormat& format, double nominalFsHz, Clock::time_point start);

    TimeBase timeBase() const { return timeBase_; }
    // One line for file headers, e.g. "sample index / 1000 Hz".
    std::string timeBaseDescription() const;
    const FrameFormat& format() const { return parser_.format(); }
    const FrameParser& parser() const { return parser_; }

    // Parses bytes read at `arrival` (later than the previous call's).
    void feed(std::span<const std::uint8_t> bytes, Clock::time_point arrival);
    // End of the stream: a final ASCII line without line break still counts.
    void finish(Clock::time_point arrival);
    // The port was lost: a frame it cut short is dropped, not joined to the bytes read
    // after a reconnect (FrameParser::dropIncompleteFrame).
    void dropIncompleteFrame() { parser_.dropIncompleteFrame(); }
    // The lost port was reopened at reopenedAt after gapS away: the next sample begins a
    // new segment (LiveSegmentStart, SegmentCause::PortReopened) that continues nothing
    // before it (FrameParser::breakOff). Reopens with no sample between them make one
    // segment, their gaps added up.
    void breakOff(double gapS, Clock::time_point reopenedAt);
    // The gap the next segment will say it follows [s]; 0 when no reopen waits for a sample.
    double pendingGapS() const { return pendingGapS_.value_or(0.0); }
    // The time stamp [s] of the newest sample taken; NaN before the first.
    double lastTakenTimeS() const { return lastTakenTimeS_; }

    Eigen::Index pendingSampleCount() const { return pending_.sampleCount(); }
    // The samples decoded since the last call (an empty block when there are none), with
    // the board resets and reopened ports among them.
    LiveBlock takeBlock();
    // What the counters grew by since the last call.
    LiveCounters takeCountIncrements();

private:
    void stampNewSamples(Eigen::Index firstNew, Clock::time_point arrival);

    FrameParser parser_;
    double nominalFsHz_;
    TimeBase timeBase_;
    Clock::time_point start_;
    double previousArrivalS_ = 0.0; // of the previous feed, seconds since start_
    double lastTimeS_ = 0.0;        // of the newest sample, for the Arrival base
    Clock::time_point newestArrival_;
    SampleBlock pending_;
    std::vector<double> pendingTimeS_;
    double lastTakenTimeS_ = std::nan(""); // of the newest sample taken
    std::optional<double> pendingGapS_;    // a reopen whose segment has no sample yet
    // Reopened-port segments among the pending samples: (first sample, gap [s]).
    std::vector<std::pair<std::size_t, double>> pendingReopens_;
    FrameParserStats countedStats_; // the stats at the last takeCountIncrements()
};

} // namespace vgyro::ui
