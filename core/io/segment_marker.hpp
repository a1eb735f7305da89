#pragma once
// The comment line vgyro's recorders write where a new segment of a recording starts,
// before its first sample: where the board reset, or where a lost port was reopened (the
// board may have reset meanwhile, and the samples of the gap are missing):
//   # segment 2: board reset after time_s=12.345 s, the samples below start again
//   # segment 3: port reopened after a gap of 4.2 s, the samples below do not continue ...
// The time axis may go back there, so the CSV reader reads one segment at a time.

#include <optional>
#include <string>
#include <string_view>

namespace vgyro {

// What began a new segment.
enum class SegmentCause {
    BoardReset,   // the time or frame counter went back
    PortReopened, // a lost port was reopened (the samples of the gap are missing)
};

// The marker line, with its newline.
std::string segmentMarkerLine(int segment, double resetAfterS);
std::string reopenedMarkerLine(int segment, double gapS);
// The segment number when comment (a comment line's text after its prefix) is a marker.
std::optional<int> segmentMarkerNumber(std::string_view comment);
// The cause a marker (as segmentMarkerNumber accepts) names; a marker naming no port
// reopen counts as a board reset, as vgyro wrote before ports were reopened.
SegmentCause segmentMarkerCause(std::string_view comment);
// For messages at a marker: "a board reset starts segment 2 here (the time starts again)",
// "a reopened port starts segment 3 here (the samples do not continue the ones above)".
std::string segmentStartWords(SegmentCause cause, int segment);

} // namespace vgyro
