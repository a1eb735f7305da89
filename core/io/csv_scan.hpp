#pragma once
// The CSV reader's text scanning: lines, field splitting, delimiter detection and the
// allocation-free data line parser (std::from_chars straight from the buffer).

#include "core/io/csv_reader.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace vgyro::scan {

inline bool isBlank(char c) {
    return c == ' ' || c == '\t';
}

inline std::string_view trimBlanks(std::string_view text) {
    while (!text.empty() && isBlank(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && isBlank(text.back())) {
        text.remove_suffix(1);
    }
    return text;
}

struct TextLine {
    std::string_view text; // without the line break
    std::size_t number = 0;
    std::size_t beginOffset = 0;
    std::size_t endOffset = 0; // offset of the next line
};

// Splits text into lines ending in "\n" or "\r\n", counting line numbers from 1.
class LineCursor {
public:
    LineCursor(std::string_view text, std::size_t offset, std::size_t lineNumber)
        : text_(text)
        , offset_(offset)
        , lineNumber_(lineNumber) {}

    bool next(TextLine& line) {
        if (offset_ >= text_.size()) {
            return false;
        }
        const std::size_t newline = text_.find('\n', offset_);
        const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
        std::string_view content = text_.substr(offset_, end - offset_);
        if (!content.empty() && content.back() == '\r') {
            content.remove_suffix(1);
        }
        line = {content, lineNumber_, offset_, std::min(end + 1, text_.size())};
        offset_ = line.endOffset;
        ++lineNumber_;
        return true;
    }

    // The number the next line gets.
    std::size_t lineNumber() const { return lineNumber_; }

private:
    std::string_view text_;
    std::size_t offset_;
    std::size_t lineNumber_;
};

enum class LineKind { Blank, Comment, Content };

// An empty commentPrefix means the file has no comment lines.
inline LineKind classify(std::string_view line, std::string_view commentPrefix) {
    const std::string_view content = trimBlanks(line);
    if (content.empty()) {
        return LineKind::Blank;
    }
    if (!commentPrefix.empty() && content.starts_with(commentPrefix)) {
        return LineKind::Comment;
    }
    return LineKind::Content;
}

// Content lines in text (not blank, not comments): the samples a file can hold at most.
std::size_t countContentLines(std::string_view text, std::string_view commentPrefix);

// True when the whole text is a number (out-of-range and non-finite values included: they
// are bad data, not column names).
bool isNumberText(std::string_view text);

// Fields of a header or sample line, blanks trimmed; quoted fields (RFC 4180) may contain
// the delimiter.
std::vector<std::string> splitFields(std::string_view line, Delimiter delimiter);

// The delimiter most of the sampled lines use.
Delimiter detectDelimiter(const std::vector<TextLine>& sample);

// What went wrong in one data line, located to the field.
struct LineProblem {
    enum class Kind { None, NotANumber, NotFinite, OutOfRange, TooFewFields, TooManyFields };
    Kind kind = Kind::None;
    std::size_t field = 0;       // 0-based field with the problem
    std::size_t fieldsFound = 0; // for the field-count problems
    std::string_view text;       // the offending field
};

// Marks a field whose value nobody wants: it is skipped, not parsed.
inline constexpr std::size_t kIgnoredField = std::numeric_limits<std::size_t>::max();

// Parses data lines of a known field count. slots[f] is where field f's value goes in the
// output row, or kIgnoredField.
class DataLineParser {
public:
    DataLineParser(Delimiter delimiter, std::vector<std::size_t> slots);

    // Fills row and returns Kind::None, or returns the first problem (row is then partly
    // written).
    LineProblem parse(std::string_view line, double* row) const;

private:
    bool isPadding(char c) const;
    const char* skipPadding(const char* p, const char* end) const;
    bool endsField(const char* p, const char* end) const;
    const char* fieldEnd(const char* p, const char* end) const;
    std::string_view fieldText(const char* begin, const char* end) const;
    const char* parseNumber(const char* p, const char* end, std::size_t field, double* row,
                            LineProblem& problem) const;
    LineProblem parseDelimited(std::string_view line, double* row) const;
    LineProblem parseWhitespaceSeparated(std::string_view line, double* row) const;

    bool whitespace_;
    char delimiter_; // unused for whitespace-separated lines
    std::vector<std::size_t> slots_;
};

} // namespace vgyro::scan
