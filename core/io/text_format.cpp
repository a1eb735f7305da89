#include "core/io/text_format.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace vgyro {

std::string shortestNumberText(double value) {
    std::array<char, kMaxShortestNumberChars> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return {buffer.data(), result.ptr};
}

std::string significantNumberText(double value, int significantDigits) {
    if (significantDigits < 1 || significantDigits > 17) {
        throw std::invalid_argument("significant digits must be 1..17, got " +
                                    std::to_string(significantDigits));
    }
    // 17 digits, sign, point, exponent: 32 characters are plenty.
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::general, significantDigits);
    return {buffer.data(), result.ptr};
}

std::string csvField(std::string_view text) {
    const bool needsQuotes = text.find_first_of(",\"") != std::string_view::npos ||
                             (!text.empty() && text.front() == '#');
    if (!needsQuotes) {
        return std::string(text);
    }
    std::string quoted = "\"";
    for (const char c : text) {
        if (c == '"') {
            quoted += '"';
        }
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

void requireSingleLine(std::string_view text, std::string_view what) {
    if (text.find_first_of("\r\n") != std::string_view::npos) {
        throw std::invalid_argument(std::string(what) + " must be a single line: '" +
                                    std::string(text) + "'");
    }
}

} // namespace vgyro
