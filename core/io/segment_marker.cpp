#include "core/io/segment_marker.hpp"

#include "core/io/text_format.hpp"

#include <charconv>

namespace vgyro {

namespace {
constexpr std::string_view kMarkerKey = "segment ";
constexpr std::string_view kReopenedWords = ": port reopened after";
} // namespace

std::string segmentMarkerLine(int segment, double resetAfterS) {
    return "# " + std::string(kMarkerKey) + std::to_string(segment) +
           ": board reset after time_s=" + shortestNumberText(resetAfterS) +
           " s, the samples below start again\n";
}

std::string reopenedMarkerLine(int segment, double gapS) {
    return "# " + std::string(kMarkerKey) + std::to_string(segment) + std::string(kReopenedWords) +
           " a gap of " + shortestNumberText(gapS) +
           " s, the samples below do not continue the ones above\n";
}

std::optional<int> segmentMarkerNumber(std::string_view comment) {
    const std::size_t start = comment.find_first_not_of(" \t");
    if (start == std::string_view::npos || comment.substr(start, kMarkerKey.size()) != kMarkerKey) {
        return std::nullopt;
    }
    const std::string_view rest = comment.substr(start + kMarkerKey.size());
    int segment = 0;
    const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), segment);
    if (error != std::errc{} || end == rest.data() + rest.size() || *end != ':' || segment < 2) {
        return std::nullopt;
    }
    return segment;
}

SegmentCause segmentMarkerCause(std::string_view comment) {
    const std::size_t colon = comment.find(':');
    return colon != std::string_view::npos &&
                   comment.substr(colon, kReopenedWords.size()) == kReopenedWords
               ? SegmentCause::PortReopened
               : SegmentCause::BoardReset;
}

std::string segmentStartWords(SegmentCause cause, int segment) {
    const std::string starts = " starts segment " + std::to_string(segment) + " here (";
    switch (cause) {
    case SegmentCause::BoardReset:
        return "a board reset" + starts + "the time starts again)";
    case SegmentCause::PortReopened:
        return "a reopened port" + starts + "the samples do not continue the ones above)";
    }
    return {};
}

} // namespace vgyro
