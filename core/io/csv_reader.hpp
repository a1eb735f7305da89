#pragma once
// Reading gyro-array recordings from delimited text (CSV, semicolon, tab or whitespace
// separated), with the layout detected from the file unless the caller pins it down.

#include "core/model/recording.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace vgyro {

// A column by header name or by 1-based position.
class ColumnRef {
public:
    // Throws std::invalid_argument for an empty name.
    static ColumnRef byName(std::string name);
    // Throws std::invalid_argument for index 0 (positions count from 1).
    static ColumnRef byIndex(std::size_t oneBasedIndex);

    bool isByName() const { return index_ == 0; }
    const std::string& name() const { return name_; }
    std::size_t index() const { return index_; }
    // "column 'gyro1'" or "column 3", for messages.
    std::string describe() const;

private:
    ColumnRef(std::string name, std::size_t index)
        : name_(std::move(name))
        , index_(index) {}
    std::string name_;
    std::size_t index_; // 1-based; 0 when selected by name
};

struct DetectColumn {}; // find the column from the header names
struct NoColumn {};     // the file has no such column
using ColumnChoice = std::variant<DetectColumn, NoColumn, ColumnRef>;

enum class Delimiter { Comma, Semicolon, Tab, Whitespace /* runs of spaces and tabs */ };

// "comma", "semicolon", "tab", "whitespace": the names options and files use.
std::string_view delimiterName(Delimiter delimiter);
// nullopt for any other name.
std::optional<Delimiter> delimiterFromName(std::string_view name);

inline constexpr std::size_t kDefaultCsvBlockBytes = 8U << 20U;
// More parse threads than this gain nothing (the merge on one thread becomes the limit).
inline constexpr std::size_t kMaxCsvParseThreads = 16;

struct CsvReadOptions {
    // nullopt: the first of tab, ';', ',' found (outside quotes) on most of the first
    // content lines, else whitespace.
    std::optional<Delimiter> delimiter;
    // nullopt: there is a header when the first non-comment line has a non-numeric field.
    std::optional<bool> hasHeader;
    // Lines starting with this (after blanks) are comments; empty: no comment lines.
    std::string commentPrefix = "#";
    // Detect: the one header name that looksLikeTimeColumn; none when there is no such
    // name or no header. Two candidates are an error.
    ColumnChoice timeColumn = DetectColumn{};
    // Detect: the one header name that looksLikeReferenceColumn, as for time.
    ColumnChoice referenceColumn = DetectColumn{};
    // Empty: every column not used as time or reference, in file order.
    std::vector<ColumnRef> gyroColumns;
    // Sample rate. nullopt: a "# fs_hz=<value>" comment before the first content line,
    // else 1 / median time step. When fs is given (here or in the comment) and there is a
    // time column, the median step must agree with it within 1 %.
    std::optional<double> fsHz;
    // Per gyro channel: value_dps = raw * scale + offset; one value for every channel or
    // one per channel. Empty: the raw value unchanged.
    std::vector<double> scale;
    std::vector<double> offset;
    enum class BadLinePolicy { Fail, Skip };
    // A bad line has a field that is not a finite number or the wrong number of fields.
    BadLinePolicy badLines = BadLinePolicy::Fail;
    // A recording with board resets has "# segment N:" comment lines where the time starts
    // again (core/io/segment_marker.hpp): the segment to read, 1-based. nullopt: such a
    // file is an error at its first marker.
    std::optional<int> segment;
    // Called during parsing with bytes done and total; return false to cancel.
    std::function<bool(std::size_t bytesDone, std::size_t bytesTotal)> progress;
    // readCsvFile reads this many bytes at a time (a line cut by a block boundary is
    // carried into the next block), so the file's text is never all in memory.
    std::size_t fileBlockBytes = kDefaultCsvBlockBytes;
    // Threads that parse the lines, each a part of every block split at line breaks, merged
    // in line order (the same samples, errors and report as one thread). 0: one per core;
    // at most kMaxCsvParseThreads.
    std::size_t parseThreads = 0;
};

struct CsvReport {
    std::size_t dataLines = 0;                        // lines that became samples
    std::size_t skippedLines = 0;                     // bad lines dropped under BadLinePolicy::Skip
    std::vector<std::size_t> firstSkippedLineNumbers; // up to kMaxReportedSkippedLines
    std::size_t timeGaps = 0;                         // time steps > 1.5 T
    std::size_t nonMonotonicSteps = 0;                // time steps <= 0 (kept under Skip)
    double maxTimeJitterS = 0.0; // max |dt - T| over the steps that are neither
    double fsHz = 0.0;           // the sample rate used
    bool fsEstimated = false;    // true when fs came from the time stamps
    Delimiter delimiter = Delimiter::Comma;
    bool hasHeader = false;
    std::vector<std::string> columnNames;       // header names of all columns; empty without header
    std::optional<std::size_t> timeColumn;      // 1-based
    std::optional<std::size_t> referenceColumn; // 1-based
    std::vector<std::size_t> gyroColumns;       // 1-based, in channel order
    int segmentCount = 1;                       // segments in the file (board resets + 1)
    int segment = 1;                            // the one read
};

inline constexpr std::size_t kMaxReportedSkippedLines = 10;

struct CsvReadResult {
    Recording recording;
    CsvReport report;
};

// A problem with the file or with the options against it. line and column are 1-based;
// 0 means the problem is not tied to one line or field.
class CsvError : public std::runtime_error {
public:
    // what() is "FILE:LINE:COLUMN: message", leaving out the parts that are 0.
    CsvError(std::string file, std::size_t line, std::size_t column, const std::string& message);
    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }
    std::size_t column() const { return column_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    std::size_t line_;
    std::size_t column_;
    std::string message_;
};

// Thrown when the progress callback returns false.
class CsvCancelled : public std::runtime_error {
public:
    explicit CsvCancelled(const std::string& sourceName);
};

// The header names detection takes for the time column: starting with "time", or the word
// "t" ("t", "t_s", "t [s]"); case-insensitive.
bool looksLikeTimeColumn(std::string_view name);
// The header names detection takes for the reference column: starting with "ref" or "true".
bool looksLikeReferenceColumn(std::string_view name);

// The delimiter, header and columns of delimited text as the reader sees them, from its
// first content lines (options.delimiter, hasHeader and commentPrefix pinned or detected as
// for reading): what a file's layout is before any column is given a role.
struct CsvLayout {
    Delimiter delimiter = Delimiter::Comma;
    bool hasHeader = false;
    std::vector<std::string> columnNames; // empty without a header line
    std::size_t columnCount = 0;          // fields of the first content line
    std::size_t firstDataLine = 0;        // 1-based line number
};

// head: the start of the text in whole lines (10 content lines are enough). Throws
// CsvError naming sourceName when there is no content line.
CsvLayout detectCsvLayout(std::string_view head, const std::string& sourceName,
                          const CsvReadOptions& options);

// Reads a regular file in blocks of options.fileBlockBytes, once, into storage sized by the
// data lines of its first block per byte (with a margin; a file with more lines grows it),
// so the peak memory is the samples plus a block or two. Other files (pipes) are read whole,
// then parsed. provenance is "csv:" + path.
CsvReadResult readCsvFile(const std::string& path, const CsvReadOptions& options);
// sourceName names the text in errors and in the provenance ("csv:" + sourceName).
CsvReadResult parseCsv(std::string_view text, const std::string& sourceName,
                       const CsvReadOptions& options);

} // namespace vgyro
