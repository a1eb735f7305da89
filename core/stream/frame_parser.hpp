#pragma once
// Bytes in, samples out: a stream parser for one FrameFormat. Bytes may arrive in any
// chunking (a frame split over several feed() calls is assembled); garbage before or between
// frames is skipped with resynchronisation on the next sync bytes (binary) or line break
// (ASCII). Nothing here allocates per frame once the internal buffer and the output block
// have grown to their working size.

#include "core/stream/frame_format.hpp"
#include "core/stream/sample_block.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vgyro {

// Counters over the whole stream since construction or reset(). The frame counters are
// disjoint: every frame the parser recognised is counted in exactly one of framesOk,
// badFrames, checksumFailures and overlongLines.
struct FrameParserStats {
    std::uint64_t bytesIn = 0;
    std::uint64_t framesOk = 0;
    // Frames with the wrong number of fields, a field that is not a number, a counter out of
    // its range or a non-finite value.
    std::uint64_t badFrames = 0;
    std::uint64_t checksumFailures = 0;
    // ASCII lines longer than the bound; their bytes are skipped up to the next line break.
    std::uint64_t overlongLines = 0;
    // Bytes that are in no ok or bad frame: garbage before a sync, the bytes of frames that
    // failed their checksum (the search for a sync restarts one byte after the failed one),
    // the bytes of overlong lines and an incomplete frame at finish().
    std::uint64_t resyncBytesSkipped = 0;
    // Samples missing according to the counter field (wrap-around taken into account),
    // whether lost on the way or in a bad frame.
    std::uint64_t droppedSamples = 0;
    // Times the counter went backwards (a device restart or a repeated frame): a jump of
    // half the counter range or more is taken as a restart, not as dropped samples.
    std::uint64_t counterRestarts = 0;
    // New segments begun because the board reset (see FrameParser::kRepeatSpan): the counter
    // went back by more than a repeated frame does, or back to 0; or, without a time field,
    // it jumped forward to 0 by more than kRepeatSpan (not a wrap: that ends at the last
    // value); or the device time went backwards. A counter wrap is never a reset.
    std::uint64_t boardResets = 0;
};

struct FrameParserOptions {
    // ASCII line length bound [bytes, line break excluded]; 0 = format.defaultMaxLineBytes().
    std::size_t maxLineBytes = 0;
};

class FrameParser {
public:
    // A counter that goes back by at most this many values (and not to 0) is a repeated or
    // swapped frame, not a board reset.
    static constexpr std::uint32_t kRepeatSpan = 16;

    // Throws FrameFormatError when the format is not valid.
    explicit FrameParser(FrameFormat format, FrameParserOptions options = {});

    // Parses what the bytes complete and appends the samples to block (whose gyroCount is
    // set to the format's; a block holding samples of another gyro count is an
    // std::invalid_argument). An incomplete frame at the end is kept for the next call.
    void feed(std::span<const std::uint8_t> bytes, SampleBlock& block);
    void feed(std::string_view bytes, SampleBlock& block);
    // End of stream: an ASCII line without a final line break is parsed; an incomplete
    // binary frame is counted as skipped bytes.
    void finish(SampleBlock& block);
    // The bytes stopped inside a frame and the rest will not come (the port was lost): the
    // incomplete frame is dropped, neither parsed (a cut ASCII line can read as a wrong
    // number) nor joined to the bytes of a later connection, and counted as skipped bytes.
    // Counter and time continuity stay.
    void dropIncompleteFrame();
    // The stream broke off and goes on from a new connection as a new segment (a lost port
    // reopened): dropIncompleteFrame(), and the next frame continues nothing before it (its
    // counter and time count no dropped samples and no board reset; the sample index starts
    // again at 0). The statistics go on.
    void breakOff();
    // Forgets buffered bytes, counter and time continuity and the statistics.
    void reset();

    const FrameFormat& format() const { return format_; }
    const FrameParserStats& stats() const { return stats_; }
    std::size_t maxLineBytes() const { return maxLineBytes_; }
    // The most recent problem in words with its stream byte offset, e.g. "byte 1234: line
    // has 5 fields, expected 7"; empty while the stream has been clean.
    const std::string& lastProblem() const { return lastProblem_; }

private:
    std::size_t parseAsciiLines(SampleBlock& block, bool endOfStream);
    std::size_t parseBinaryFrames(SampleBlock& block);
    bool parseAsciiLine(std::string_view line, std::uint64_t lineOffset, SampleBlock& block);
    bool decodeBinaryFrame(const std::uint8_t* frame, std::uint64_t frameOffset,
                           SampleBlock& block);
    void acceptSample(const double* ratesDps, std::uint32_t counter, double timeS,
                      double referenceDps, SampleBlock& block);
    bool counterSaysReset(std::uint32_t counter, std::uint64_t gap) const;
    void noteProblem(std::uint64_t offset, std::string_view what);

    FrameFormat format_;
    std::size_t maxLineBytes_;
    std::size_t frameBytes_ = 0; // binary
    FrameParserStats stats_;
    std::string lastProblem_;
    std::vector<std::uint8_t> buffer_; // bytes not yet consumed
    std::uint64_t bufferOffset_ = 0;   // stream offset of buffer_[0]
    bool discardingLine_ = false;      // inside an overlong ASCII line
    std::vector<double> fieldValues_;  // one frame's gyro rates [deg/s]
    bool haveLastCounter_ = false;
    std::uint32_t lastCounter_ = 0;
    bool haveLastTime_ = false;
    double lastTimeS_ = 0.0;
    std::uint64_t nextSampleIndex_ = 0;
};

} // namespace vgyro
