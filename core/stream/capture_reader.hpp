#pragma once
// A raw capture of live frames (the bytes a board sent, as the live recorder saves them)
// read through the same FrameParser as the live path, into a Recording. The parser's
// counters say what was lost on the way.

#include "core/model/recording.hpp"
#include "core/stream/frame_format.hpp"
#include "core/stream/frame_parser.hpp"

#include <optional>
#include <stdexcept>
#include <string>

namespace vgyro {

struct CaptureReadResult {
    Recording recording;
    FrameParserStats stats;
    std::string lastProblem; // the parser's last problem with its byte offset, or ""
};

// what() is "FILE: message".
class CaptureError : public std::runtime_error {
public:
    CaptureError(const std::string& file, const std::string& message)
        : std::runtime_error(file + ": " + message) {}
};

// The time axis is the frames' device time when the format has one (fsHz, when given, is
// checked against it), else sample index / fsHz, so dropped samples leave gaps. Throws
// CaptureError when the file cannot be read, has no good frame, or has neither time
// stamps nor fsHz; the time axis must increase (a board reset inside the capture is an
// error naming the sample).
CaptureReadResult readCapture(const std::string& path, const FrameFormat& format,
                              std::optional<double> fsHz);

// "1000 frames ok, 3 bad, 1 checksum failures, 0 overlong lines, 12 bytes skipped, 4
// dropped samples, 0 counter restarts, 0 board resets": the counters in one line.
std::string describeParserStats(const FrameParserStats& stats);

} // namespace vgyro
