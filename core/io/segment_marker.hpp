#pragma once
// The comment line vgyro's recorders write where a board reset starts a new segment of a
// recording, before the new segment's first sample:
//   # segment 2: board reset after time_s=12.345 s, the samples below start again
// The time axis goes back there, so the CSV reader reads one segment at a time.

#include <optional>
#include <string>
#include <string_view>

namespace vgyro {

// The marker line, with its newline.
std::string segmentMarkerLine(int segment, double resetAfterS);
// The segment number when comment (a comment line's text after its prefix) is a marker.
std::optional<int> segmentMarkerNumber(std::string_view comment);

} // namespace vgyro
