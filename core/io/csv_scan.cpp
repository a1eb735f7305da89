#include "core/io/csv_scan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace vgyro::scan {
namespace {

char delimiterChar(Delimiter delimiter) {
    switch (delimiter) {
    case Delimiter::Comma:
        return ',';
    case Delimiter::Semicolon:
        return ';';
    case Delimiter::Tab:
        return '\t';
    case Delimiter::Whitespace:
        break;
    }
    return ' ';
}

// from_chars rejects an explicit plus sign; skip one unless a second sign follows.
const char* skipPlusSign(const char* first, const char* last) {
    if (last - first > 1 && *first == '+' && first[1] != '-') {
        return first + 1;
    }
    return first;
}

bool containsOutsideQuotes(std::string_view line, char delimiter) {
    bool quoted = false;
    for (const char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == delimiter && !quoted) {
            return true;
        }
    }
    return false;
}

std::string unquoted(std::string_view field) {
    field = trimBlanks(field);
    if (field.size() < 2 || field.front() != '"' || field.back() != '"') {
        return std::string(field);
    }
    std::string text;
    field = field.substr(1, field.size() - 2);
    for (std::size_t i = 0; i < field.size(); ++i) {
        text += field[i];
        if (field[i] == '"' && i + 1 < field.size() && field[i + 1] == '"') {
            ++i; // "" stands for one quote
        }
    }
    return text;
}

} // namespace

std::size_t countContentLines(std::string_view text, std::string_view commentPrefix) {
    std::size_t count = 0;
    LineCursor cursor(text, 0, 1);
    TextLine line;
    while (cursor.next(line)) {
        if (classify(line.text, commentPrefix) == LineKind::Content) {
            ++count;
        }
    }
    return count;
}

bool isNumberText(std::string_view text) {
    const char* last = text.data() + text.size();
    double value = 0.0;
    const auto result = std::from_chars(skipPlusSign(text.data(), last), last, value);
    return !text.empty() && result.ptr == last &&
           (result.ec == std::errc{} || result.ec == std::errc::result_out_of_range);
}

std::vector<std::string> splitFields(std::string_view line, Delimiter delimiter) {
    std::vector<std::string> fields;
    const bool whitespace = delimiter == Delimiter::Whitespace;
    const char separator = delimiterChar(delimiter);
    if (whitespace) {
        line = trimBlanks(line);
    }
    bool quoted = false;
    std::size_t fieldBegin = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        const bool atEnd = i == line.size();
        if (!atEnd && line[i] == '"') {
            quoted = !quoted;
            continue;
        }
        const bool atSeparator =
            !atEnd && !quoted && (whitespace ? isBlank(line[i]) : line[i] == separator);
        if (!atEnd && !atSeparator) {
            continue;
        }
        fields.push_back(unquoted(line.substr(fieldBegin, i - fieldBegin)));
        if (whitespace) {
            while (i + 1 < line.size() && isBlank(line[i + 1])) {
                ++i;
            }
        }
        fieldBegin = i + 1;
    }
    return fields;
}

// The first of tab, ';', ',' found on most sampled lines (one short or broken line must
// not change the verdict); tab first because names may contain the others, ';' before ','
// because ',' may be a decimal separator.
Delimiter detectDelimiter(const std::vector<TextLine>& sample) {
    for (const Delimiter candidate : {Delimiter::Tab, Delimiter::Semicolon, Delimiter::Comma}) {
        const char c = delimiterChar(candidate);
        const auto linesWith =
            std::count_if(sample.begin(), sample.end(), [c](const TextLine& line) {
                return containsOutsideQuotes(line.text, c);
            });
        if (2 * static_cast<std::size_t>(linesWith) > sample.size()) {
            return candidate;
        }
    }
    return Delimiter::Whitespace;
}

DataLineParser::DataLineParser(Delimiter delimiter, std::vector<std::size_t> slots)
    : whitespace_(delimiter == Delimiter::Whitespace)
    , delimiter_(delimiterChar(delimiter))
    , slots_(std::move(slots)) {}

LineProblem DataLineParser::parse(std::string_view line, double* row) const {
    return whitespace_ ? parseWhitespaceSeparated(line, row) : parseDelimited(line, row);
}

// Blanks around a field; never the delimiter itself (a tab in tab-separated files).
bool DataLineParser::isPadding(char c) const {
    return isBlank(c) && (whitespace_ || c != delimiter_);
}

const char* DataLineParser::skipPadding(const char* p, const char* end) const {
    while (p != end && isPadding(*p)) {
        ++p;
    }
    return p;
}

bool DataLineParser::endsField(const char* p, const char* end) const {
    return p == end || (whitespace_ ? isBlank(*p) : *p == delimiter_);
}

const char* DataLineParser::fieldEnd(const char* p, const char* end) const {
    while (!endsField(p, end)) {
        ++p;
    }
    return p;
}

std::string_view DataLineParser::fieldText(const char* begin, const char* end) const {
    return trimBlanks({begin, static_cast<std::size_t>(fieldEnd(begin, end) - begin)});
}

// Parses the number at p into its row slot; returns the end of the field, or nullptr after
// filling problem.
const char* DataLineParser::parseNumber(const char* p, const char* end, std::size_t field,
                                        double* row, LineProblem& problem) const {
    using Kind = LineProblem::Kind;
    double value = 0.0;
    const auto [numberEnd, ec] = std::from_chars(skipPlusSign(p, end), end, value);
    // Delimited fields may have blanks before the delimiter; in whitespace-separated lines
    // the blanks are the delimiter.
    const char* after = whitespace_ ? numberEnd : skipPadding(numberEnd, end);
    if (ec == std::errc::invalid_argument || !endsField(after, end)) {
        problem = {Kind::NotANumber, field, 0, fieldText(p, end)};
        return nullptr;
    }
    if (ec == std::errc::result_out_of_range || !std::isfinite(value) ||
        std::abs(value) > kMaxValueMagnitude) {
        problem = {ec == std::errc{} && !std::isfinite(value) ? Kind::NotFinite : Kind::OutOfRange,
                   field, 0, fieldText(p, end)};
        return nullptr;
    }
    row[slots_[field]] = value;
    return after;
}

LineProblem DataLineParser::parseDelimited(std::string_view line, double* row) const {
    using Kind = LineProblem::Kind;
    const char* p = line.data();
    const char* const end = p + line.size();
    const std::size_t fieldCount = slots_.size();
    LineProblem problem;
    for (std::size_t field = 0; field < fieldCount; ++field) {
        p = skipPadding(p, end);
        p = slots_[field] == kIgnoredField ? fieldEnd(p, end)
                                           : parseNumber(p, end, field, row, problem);
        if (p == nullptr) {
            return problem;
        }
        const bool lastField = field + 1 == fieldCount;
        if (p == end) {
            if (!lastField) {
                return {Kind::TooFewFields, field + 1, field + 1, {}};
            }
        } else if (lastField) {
            const auto extra = static_cast<std::size_t>(std::count(p, end, delimiter_));
            return {Kind::TooManyFields, fieldCount, fieldCount + extra, {}};
        } else {
            ++p; // past the delimiter
        }
    }
    return problem;
}

LineProblem DataLineParser::parseWhitespaceSeparated(std::string_view line, double* row) const {
    using Kind = LineProblem::Kind;
    const char* p = line.data();
    const char* const end = p + line.size();
    const std::size_t fieldCount = slots_.size();
    LineProblem problem;
    for (std::size_t field = 0; field < fieldCount; ++field) {
        p = skipPadding(p, end);
        if (p == end) {
            return {Kind::TooFewFields, field, field, {}};
        }
        p = slots_[field] == kIgnoredField ? fieldEnd(p, end)
                                           : parseNumber(p, end, field, row, problem);
        if (p == nullptr) {
            return problem;
        }
    }
    std::size_t found = fieldCount;
    for (p = skipPadding(p, end); p != end; p = skipPadding(fieldEnd(p, end), end)) {
        ++found;
    }
    if (found != fieldCount) {
        return {Kind::TooManyFields, fieldCount, found, {}};
    }
    return problem;
}

} // namespace vgyro::scan
