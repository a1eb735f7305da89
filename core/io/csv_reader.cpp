#include "io/csv_reader.hpp"

#include "io/csv_scan.hpp"
#include "io/recording_columns.hpp"
#include "io/text_format.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace vgyro::io {
namespace {

using scan::LineKind;
using scan::LineProblem;
using scan::TextLine;
using scan::trimBlanks;

constexpr std::size_t kDetectionLines = 10;           // content lines sampled for layout
constexpr std::size_t kProgressStepBytes = 4U << 20U; // callback granularity
constexpr std::size_t kMaxQuotedFieldChars = 40;      // field text shown in messages
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::string_view kFsCommentKey = "fs_hz";

std::string lowercase(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
        return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    });
    return lower;
}

std::string quotedForMessage(std::string_view text) {
    if (text.size() > kMaxQuotedFieldChars) {
        return "'" + std::string(text.substr(0, kMaxQuotedFieldChars)) + "...'";
    }
    return "'" + std::string(text) + "'";
}

CsvError lineError(const std::string& source, std::size_t lineNumber, std::size_t fieldCount,
                   const LineProblem& problem) {
    using Kind = LineProblem::Kind;
    const std::size_t column = problem.field + 1;
    switch (problem.kind) {
    case Kind::NotANumber:
        return {source, lineNumber, column,
                problem.text.empty()
                    ? "expected a number, found an empty field"
                    : "expected a number, found " + quotedForMessage(problem.text)};
    case Kind::NotFinite:
        return {source, lineNumber, column,
                "expected a finite number, found " + quotedForMessage(problem.text)};
    case Kind::OutOfRange:
        return {source, lineNumber, column,
                "number out of range, found " + quotedForMessage(problem.text)};
    case Kind::TooFewFields:
    case Kind::TooManyFields:
    case Kind::None:
        break;
    }
    return {source, lineNumber, column,
            "expected " + std::to_string(fieldCount) + " fields, found " +
                std::to_string(problem.fieldsFound)};
}

// What the lines before the data say: "# fs_hz=" comments and the first content lines.
struct Prelude {
    std::vector<TextLine> sample; // first content lines (header included)
    std::optional<double> commentFsHz;
};

std::optional<double> parseFsComment(std::string_view comment, const std::string& source,
                                     std::size_t lineNumber) {
    comment = trimBlanks(comment);
    if (!comment.starts_with(kFsCommentKey)) {
        return std::nullopt;
    }
    std::string_view rest = trimBlanks(comment.substr(kFsCommentKey.size()));
    if (!rest.starts_with('=')) {
        return std::nullopt;
    }
    rest = trimBlanks(rest.substr(1));
    double fsHz = 0.0;
    const auto result = std::from_chars(rest.data(), rest.data() + rest.size(), fsHz);
    if (result.ec != std::errc{} || result.ptr != rest.data() + rest.size() ||
        !std::isfinite(fsHz) || !(fsHz > 0.0)) {
        throw CsvError(source, lineNumber, 0,
                       "invalid sample rate in comment, found " + quotedForMessage(rest));
    }
    return fsHz;
}

Prelude scanPrelude(std::string_view text, std::size_t offset, const std::string& source,
                    const CsvReadOptions& options) {
    Prelude prelude;
    scan::LineCursor cursor(text, offset, 1);
    TextLine line;
    while (prelude.sample.size() < kDetectionLines && cursor.next(line)) {
        const LineKind kind = scan::classify(line.text, options.commentPrefix);
        if (kind == LineKind::Content) {
            prelude.sample.push_back(line);
        } else if (kind == LineKind::Comment && prelude.sample.empty()) {
            const std::string_view comment =
                trimBlanks(line.text).substr(options.commentPrefix.size());
            const auto fsHz = parseFsComment(comment, source, line.number);
            if (fsHz && prelude.commentFsHz && *fsHz != *prelude.commentFsHz) {
                throw CsvError(source, line.number, 0,
                               "conflicting sample rates in comments: " +
                                   shortestNumberText(*prelude.commentFsHz) + " and " +
                                   shortestNumberText(*fsHz) + " Hz");
            }
            if (fsHz) {
                prelude.commentFsHz = fsHz;
            }
        }
    }
    return prelude;
}

// Delimiter, header and field count of the file.
struct FileLayout {
    Delimiter delimiter = Delimiter::Comma;
    bool hasHeader = false;
    std::vector<std::string> names; // header names, empty without header
    std::size_t fieldCount = 0;
    std::size_t layoutLine = 0; // header line, else first data line: where column errors point
    std::size_t dataOffset = 0;
    std::size_t dataLineNumber = 0;
};

FileLayout detectLayout(const Prelude& prelude, const std::string& source,
                        const CsvReadOptions& options) {
    if (prelude.sample.empty()) {
        throw CsvError(source, 0, 0, "no data lines");
    }
    const TextLine& first = prelude.sample.front();
    FileLayout layout;
    layout.delimiter = options.delimiter.value_or(scan::detectDelimiter(prelude.sample));
    const std::vector<std::string> firstFields = scan::splitFields(first.text, layout.delimiter);
    layout.hasHeader = options.hasHeader.value_or(
        !std::all_of(firstFields.begin(), firstFields.end(), scan::isNumberText));
    layout.fieldCount = firstFields.size();
    layout.layoutLine = first.number;
    if (layout.hasHeader) {
        layout.names = firstFields;
        layout.dataOffset = first.endOffset;
        layout.dataLineNumber = first.number + 1;
    } else {
        layout.dataOffset = first.beginOffset;
        layout.dataLineNumber = first.number;
    }
    return layout;
}

// Which field plays which role, 0-based.
struct ColumnSelection {
    std::optional<std::size_t> time;
    std::optional<std::size_t> reference;
    std::vector<std::size_t> gyros;
};

// Resolves the options' column choices against the file, each column used once.
class ColumnResolver {
public:
    ColumnResolver(const FileLayout& layout, const std::string& source)
        : layout_(layout)
        , roles_(layout.names, layout.fieldCount,
                 [&source, line = layout.layoutLine](const std::string& message) {
                     throw CsvError(source, line, 0, message);
                 }) {}

    ColumnSelection resolve(const CsvReadOptions& options) {
        const auto byRef = [this](const ColumnRef& ref) { return find(ref); };
        ColumnSelection selection;
        selection.time = roles_.claimGiven(options.timeColumn, "time", byRef);
        selection.reference = roles_.claimGiven(options.referenceColumn, "reference", byRef);
        for (const ColumnRef& ref : options.gyroColumns) {
            selection.gyros.push_back(roles_.claim(byRef(ref), "gyro"));
        }
        if (std::holds_alternative<DetectColumn>(options.timeColumn)) {
            selection.time = roles_.claimDetected(looksLikeTimeColumn, "time");
        }
        if (std::holds_alternative<DetectColumn>(options.referenceColumn)) {
            selection.reference = roles_.claimDetected(looksLikeReferenceColumn, "reference");
        }
        if (options.gyroColumns.empty()) {
            selection.gyros = roles_.unclaimed();
        }
        if (selection.gyros.size() < 2) {
            roles_.fail("at least 2 gyro columns needed, found " +
                        std::to_string(selection.gyros.size()));
        }
        return selection;
    }

private:
    std::string columnList() const {
        std::string list;
        for (const std::string& name : layout_.names) {
            list += (list.empty() ? "" : ", ") + name;
        }
        return list;
    }

    std::size_t find(const ColumnRef& ref) const {
        if (!ref.isByName()) {
            if (ref.index() > layout_.fieldCount) {
                roles_.fail(ref.describe() + " out of range (the file has " +
                            std::to_string(layout_.fieldCount) + " columns)");
            }
            return ref.index() - 1;
        }
        if (!layout_.hasHeader) {
            roles_.fail(ref.describe() + " given by name, but the file has no header line");
        }
        const auto& names = layout_.names;
        const auto match = std::find(names.begin(), names.end(), ref.name());
        if (match == names.end()) {
            roles_.fail("unknown column '" + ref.name() + "' (columns are: " + columnList() + ")");
        }
        if (std::find(match + 1, names.end(), ref.name()) != names.end()) {
            roles_.fail("column name '" + ref.name() + "' is ambiguous (it names several columns)");
        }
        return static_cast<std::size_t>(match - names.begin());
    }

    const FileLayout& layout_;
    ColumnRoles roles_;
};

std::vector<std::string> channelNamesOf(const FileLayout& layout,
                                        const std::vector<std::size_t>& gyros) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < gyros.size(); ++i) {
        names.push_back(
            channelNameFromColumn(layout.hasHeader ? layout.names[gyros[i]] : std::string(), i));
    }
    return names;
}

void checkCalibration(const std::vector<double>& values, const char* what, std::size_t gyroCount,
                      const std::string& source) {
    if (!values.empty() && values.size() != gyroCount) {
        throw CsvError(source, 0, 0,
                       std::to_string(values.size()) + " " + what + " values given for " +
                           std::to_string(gyroCount) + " gyro channels");
    }
    if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
        throw CsvError(source, 0, 0, std::string(what) + " values must be finite");
    }
}

// The parsed samples in Recording's layout. Storage is sized for every line up front, so
// samples are written in place; it is trimmed (one copy) only when some lines were not
// samples.
struct ParsedData {
    Eigen::MatrixXd gyroDps;      // N x K
    Eigen::VectorXd timeS;        // K, empty without a time column
    Eigen::VectorXd referenceDps; // K, empty without a reference column
    Eigen::Index sampleCount = 0;
    std::size_t skippedLines = 0;
    std::vector<std::size_t> firstSkippedLineNumbers;
};

// Lines in text (a last line without a line break counts too): an upper bound on the
// samples, and exact for a file of data lines only, which then needs no trimming copy.
Eigen::Index countLines(std::string_view text) {
    Eigen::Index lines = text.empty() || text.back() == '\n' ? 0 : 1;
    for (std::size_t pos = text.find('\n'); pos != std::string_view::npos;
         pos = text.find('\n', pos + 1)) {
        ++lines;
    }
    return lines;
}

class ProgressReporter {
public:
    ProgressReporter(const CsvReadOptions& options, std::size_t totalBytes,
                     const std::string& source)
        : callback_(options.progress)
        , totalBytes_(totalBytes)
        , source_(source) {}

    void at(std::size_t bytesDone) {
        if (callback_ && bytesDone >= nextReportBytes_) {
            report(bytesDone);
            nextReportBytes_ = bytesDone + kProgressStepBytes;
        }
    }
    void finished() {
        if (callback_) {
            report(totalBytes_);
        }
    }

private:
    void report(std::size_t bytesDone) {
        if (!callback_(bytesDone, totalBytes_)) {
            throw CsvCancelled(source_);
        }
    }

    const std::function<bool(std::size_t, std::size_t)>& callback_;
    std::size_t totalBytes_;
    const std::string& source_;
    std::size_t nextReportBytes_ = 0;
};

ParsedData parseData(std::string_view text, const FileLayout& layout,
                     const ColumnSelection& selection, const std::string& source,
                     const CsvReadOptions& options) {
    const std::size_t gyroCount = selection.gyros.size();
    std::vector<std::size_t> slots(layout.fieldCount, scan::kIgnoredField);
    for (std::size_t i = 0; i < gyroCount; ++i) {
        slots[selection.gyros[i]] = i;
    }
    const std::size_t timeSlot = gyroCount;
    const std::size_t referenceSlot = gyroCount + (selection.time ? 1 : 0);
    if (selection.time) {
        slots[*selection.time] = timeSlot;
    }
    if (selection.reference) {
        slots[*selection.reference] = referenceSlot;
    }
    const scan::DataLineParser parser(layout.delimiter, std::move(slots));

    const Eigen::Index capacity = countLines(text.substr(layout.dataOffset));
    ParsedData data;
    data.gyroDps.resize(static_cast<Eigen::Index>(gyroCount), capacity);
    data.timeS.resize(selection.time ? capacity : 0);
    data.referenceDps.resize(selection.reference ? capacity : 0);

    const bool skipBadLines = options.badLines == CsvReadOptions::BadLinePolicy::Skip;
    std::vector<double> row(referenceSlot + 1);
    std::size_t previousTimeLine = 0;
    ProgressReporter progress(options, text.size(), source);
    scan::LineCursor cursor(text, layout.dataOffset, layout.dataLineNumber);
    TextLine line;
    while (cursor.next(line)) {
        progress.at(line.beginOffset);
        if (scan::classify(line.text, options.commentPrefix) != LineKind::Content) {
            continue;
        }
        const LineProblem problem = parser.parse(line.text, row.data());
        if (problem.kind != LineProblem::Kind::None) {
            if (!skipBadLines) {
                throw lineError(source, line.number, layout.fieldCount, problem);
            }
            ++data.skippedLines;
            if (data.firstSkippedLineNumbers.size() < kMaxReportedSkippedLines) {
                data.firstSkippedLineNumbers.push_back(line.number);
            }
            continue;
        }
        const Eigen::Index k = data.sampleCount++;
        if (selection.time) {
            const double timeS = row[timeSlot];
            if (!skipBadLines && k > 0 && !(timeS > data.timeS[k - 1])) {
                throw CsvError(source, line.number, *selection.time + 1,
                               "time stamps not increasing: " + shortestNumberText(timeS) +
                                   " s after " + shortestNumberText(data.timeS[k - 1]) +
                                   " s at line " + std::to_string(previousTimeLine));
            }
            data.timeS[k] = timeS;
            previousTimeLine = line.number;
        }
        std::copy_n(row.begin(), gyroCount, data.gyroDps.col(k).data());
        if (selection.reference) {
            data.referenceDps[k] = row[referenceSlot];
        }
    }
    progress.finished();
    if (data.sampleCount < capacity) { // comments, blank or skipped lines
        data.gyroDps.conservativeResize(Eigen::NoChange, data.sampleCount);
        data.timeS.conservativeResize(selection.time ? data.sampleCount : 0);
        data.referenceDps.conservativeResize(selection.reference ? data.sampleCount : 0);
    }
    return data;
}

TimingFindings csvTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz,
                         const std::string& source) {
    try {
        return analyseTiming(timeS, givenFsHz);
    } catch (const TimingError& error) {
        throw CsvError(source, 0, 0, error.what());
    }
}

class FileDescriptor {
public:
    explicit FileDescriptor(int fd)
        : fd_(fd) {}
    ~FileDescriptor() { ::close(fd_); }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

std::string systemErrorText(int errorNumber) {
    return std::generic_category().message(errorNumber);
}

std::string readWholeFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        throw CsvError(path, 0, 0, "cannot open: " + systemErrorText(errno));
    }
    const FileDescriptor file(fd);
    struct stat info {};
    if (::fstat(file.get(), &info) != 0) {
        throw CsvError(path, 0, 0, "cannot stat: " + systemErrorText(errno));
    }
    // One byte more than the size, so a regular file needs one read plus the one that
    // sees the end; anything that grows or has no size (a pipe) grows the buffer.
    std::string content(static_cast<std::size_t>(info.st_size) + 1, '\0');
    std::size_t done = 0;
    for (;;) {
        if (done == content.size()) {
            content.resize(2 * content.size());
        }
        const ssize_t count = ::read(file.get(), content.data() + done, content.size() - done);
        if (count < 0 && errno == EINTR) {
            continue;
        }
        if (count < 0) {
            throw CsvError(path, 0, 0, "cannot read: " + systemErrorText(errno));
        }
        if (count == 0) {
            break;
        }
        done += static_cast<std::size_t>(count);
    }
    content.resize(done);
    return content;
}

std::string locationPrefix(const std::string& file, std::size_t line, std::size_t column) {
    std::string prefix = file;
    if (line > 0) {
        prefix += ":" + std::to_string(line);
        if (column > 0) {
            prefix += ":" + std::to_string(column);
        }
    }
    return prefix + ": ";
}

} // namespace

bool looksLikeTimeColumn(std::string_view name) {
    const std::string lower = lowercase(name);
    const bool wordT = lower.starts_with('t') &&
                       (lower.size() == 1 || !std::isalnum(static_cast<unsigned char>(lower[1])));
    return lower.starts_with("time") || wordT;
}

bool looksLikeReferenceColumn(std::string_view name) {
    const std::string lower = lowercase(name);
    return lower.starts_with("ref") || lower.starts_with("true");
}

ColumnRef ColumnRef::byName(std::string name) {
    if (name.empty()) {
        throw std::invalid_argument("a column name must not be empty");
    }
    return {std::move(name), 0};
}

ColumnRef ColumnRef::byIndex(std::size_t oneBasedIndex) {
    if (oneBasedIndex == 0) {
        throw std::invalid_argument("column numbers count from 1");
    }
    return {std::string(), oneBasedIndex};
}

std::string ColumnRef::describe() const {
    return isByName() ? "column '" + name_ + "'" : "column " + std::to_string(index_);
}

CsvError::CsvError(std::string file, std::size_t line, std::size_t column,
                   const std::string& message)
    : std::runtime_error(locationPrefix(file, line, column) + message)
    , file_(std::move(file))
    , line_(line)
    , column_(column)
    , message_(message) {}

CsvCancelled::CsvCancelled(const std::string& sourceName)
    : std::runtime_error("reading '" + sourceName + "' was cancelled") {}

CsvReadResult parseCsv(std::string_view text, const std::string& sourceName,
                       const CsvReadOptions& options) {
    if (options.fsHz && !(std::isfinite(*options.fsHz) && *options.fsHz > 0.0)) {
        throw CsvError(sourceName, 0, 0,
                       "sample rate must be > 0 Hz, got " + shortestNumberText(*options.fsHz));
    }
    const std::size_t bodyOffset = text.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
    const Prelude prelude = scanPrelude(text, bodyOffset, sourceName, options);
    const FileLayout layout = detectLayout(prelude, sourceName, options);
    const ColumnSelection selection = ColumnResolver(layout, sourceName).resolve(options);
    const std::size_t gyroCount = selection.gyros.size();
    checkCalibration(options.scale, "scale", gyroCount, sourceName);
    checkCalibration(options.offset, "offset", gyroCount, sourceName);
    const std::optional<double> givenFsHz = options.fsHz ? options.fsHz : prelude.commentFsHz;
    if (!selection.time && !givenFsHz) {
        throw CsvError(sourceName, 0, 0, "no time column and no sample rate given (use fs)");
    }

    ParsedData data = parseData(text, layout, selection, sourceName, options);
    const Eigen::Index sampleCount = data.sampleCount;
    if (sampleCount == 0) {
        throw CsvError(sourceName, 0, 0,
                       data.skippedLines == 0 ? "no data lines"
                                              : "no data lines (bad lines skipped: " +
                                                    std::to_string(data.skippedLines) + ")");
    }
    const TimingFindings timing =
        selection.time ? csvTiming(data.timeS, givenFsHz, sourceName) : TimingFindings{*givenFsHz};

    CsvReadResult result;
    Recording& recording = result.recording;
    recording.fsHz = timing.fsHz;
    recording.ratesDps = std::move(data.gyroDps);
    const auto channels = static_cast<Eigen::Index>(gyroCount);
    if (!options.scale.empty()) {
        recording.ratesDps.array().colwise() *=
            Eigen::Map<const Eigen::ArrayXd>(options.scale.data(), channels);
    }
    if (!options.offset.empty()) {
        recording.ratesDps.array().colwise() +=
            Eigen::Map<const Eigen::ArrayXd>(options.offset.data(), channels);
    }
    recording.timeS =
        selection.time ? std::move(data.timeS) : Recording::uniformTimeS(sampleCount, timing.fsHz);
    if (selection.reference) {
        recording.referenceDps = std::move(data.referenceDps);
    }
    recording.channelNames = channelNamesOf(layout, selection.gyros);
    recording.provenance = "csv:" + sourceName;
    recording.validate();

    CsvReport& report = result.report;
    report.dataLines = static_cast<std::size_t>(sampleCount);
    report.skippedLines = data.skippedLines;
    report.firstSkippedLineNumbers = std::move(data.firstSkippedLineNumbers);
    report.timeGaps = timing.gaps;
    report.nonMonotonicSteps = timing.nonMonotonicSteps;
    report.maxTimeJitterS = timing.maxJitterS;
    report.fsHz = timing.fsHz;
    report.fsEstimated = timing.fsEstimated;
    report.delimiter = layout.delimiter;
    report.hasHeader = layout.hasHeader;
    report.columnNames = layout.names;
    report.timeColumn = oneBased(selection.time);
    report.referenceColumn = oneBased(selection.reference);
    report.gyroColumns = oneBased(selection.gyros);
    return result;
}

CsvReadResult readCsvFile(const std::string& path, const CsvReadOptions& options) {
    const std::string content = readWholeFile(path);
    return parseCsv(content, path, options);
}

} // namespace vgyro::io
