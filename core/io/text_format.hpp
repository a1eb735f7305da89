#pragma once
// Number and field formatting shared by the CSV writer, the CSV reader's messages and
// report tables, so every output spells numbers and quotes fields the same way.

#include <string>
#include <string_view>

namespace vgyro {

// Longest text std::to_chars produces for a double in shortest round-trip form.
inline constexpr std::size_t kMaxShortestNumberChars = 32;

// Shortest text that reads back as exactly the same double (std::to_chars).
std::string shortestNumberText(double value);

// value with significantDigits significant digits (printf %g style, locale independent).
// Throws std::invalid_argument unless 1 <= significantDigits <= 17.
std::string significantNumberText(double value, int significantDigits);

// One CSV field, quoted per RFC 4180 when it contains a comma or a quote. A field starting
// with '#' is quoted as well, so that readers treating '#' lines as comments keep it.
std::string csvField(std::string_view text);

// Throws std::invalid_argument naming `what` when text contains a line break: every
// output here is line based, and an embedded break would corrupt it.
void requireSingleLine(std::string_view text, std::string_view what);

} // namespace vgyro
