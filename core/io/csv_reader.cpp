#include "core/io/csv_reader.hpp"

#include "core/io/csv_scan.hpp"
#include "core/io/recording_columns.hpp"
#include "core/io/segment_marker.hpp"
#include "core/io/text_file.hpp"
#include "core/io/text_format.hpp"
#include "core/model/huge_pages.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <future>
#include <numeric>
#include <thread>

namespace vgyro {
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
// Text parsed between two merges (and progress reports): small enough that the threads'
// rows are a few MB, large enough that starting the threads costs nothing measurable.
constexpr std::size_t kParseWindowBytes = 2U << 20U;
// A thread's share of a window is at least this, so short texts are parsed by one thread.
constexpr std::size_t kMinPieceBytes = 64U << 10U;
// A file's data lines are estimated from its first block's with this margin (storage beyond
// the last sample is never written, so it costs address space, not memory).
constexpr double kLineEstimateMargin = 1.0 / 16.0;
constexpr Eigen::Index kMinGrowthSamples = 1024;

std::string lowercase(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
        return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    });
    return lower;
}

// The field in quotes, shortened, with control bytes (a NUL...) shown as \xNN.
std::string quotedForMessage(std::string_view text) {
    const bool shortened = text.size() > kMaxQuotedFieldChars;
    std::string quoted = "'";
    for (const char c : text.substr(0, kMaxQuotedFieldChars)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7F) {
            static constexpr char kHex[] = "0123456789ABCDEF";
            quoted += {'\\', 'x', kHex[byte >> 4U], kHex[byte & 0xFU]};
        } else {
            quoted += c;
        }
    }
    return quoted + (shortened ? "...'" : "'");
}

void checkLineLength(const TextLine& line, const std::string& source) {
    if (line.text.size() > kMaxLineBytes) {
        throw CsvError(source, line.number, 0, overlongLineMessage());
    }
}

void checkEncoding(std::string_view head, const std::string& source) {
    if (const std::optional<EncodingProblem> problem = encodingProblem(head)) {
        throw CsvError(source, problem->line, problem->column, problem->message);
    }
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
                "number out of range (beyond +-1e100 the statistics overflow), found " +
                    quotedForMessage(problem.text)};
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
        checkLineLength(line, source);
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
        if (const auto problem = gyroCountProblem(selection.gyros.size())) {
            roles_.fail(*problem); // before the data are read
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

// What is decided from the first lines, before any data is parsed.
struct ReadPlan {
    FileLayout layout;
    ColumnSelection selection;
    std::optional<double> givenFsHz; // from the options, else from a "# fs_hz=" comment
};

// head: the text, or the start of it in whole lines up to kDetectionLines content lines.
ReadPlan planRead(std::string_view head, const std::string& source, const CsvReadOptions& options) {
    if (options.fsHz && !(std::isfinite(*options.fsHz) && *options.fsHz > 0.0)) {
        throw CsvError(source, 0, 0,
                       "sample rate must be > 0 Hz, got " + shortestNumberText(*options.fsHz));
    }
    if (options.segment && *options.segment < 1) {
        throw CsvError(source, 0, 0,
                       "segment must be 1 or more, got " + std::to_string(*options.segment));
    }
    checkEncoding(head, source);
    const std::size_t bodyOffset = head.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
    const Prelude prelude = scanPrelude(head, bodyOffset, source, options);
    ReadPlan plan{detectLayout(prelude, source, options), {}, {}};
    plan.selection = ColumnResolver(plan.layout, source).resolve(options);
    if (const auto problem =
            calibrationProblem(options.scale, options.offset, plan.selection.gyros.size())) {
        throw CsvError(source, 0, 0, *problem);
    }
    plan.givenFsHz = options.fsHz ? options.fsHz : prelude.commentFsHz;
    if (!plan.selection.time && !plan.givenFsHz) {
        throw CsvError(source, 0, 0, "no time column and no sample rate given (use fs)");
    }
    return plan;
}

// The parsed samples in Recording's layout.
struct ParsedData {
    Eigen::MatrixXd gyroDps;      // N x K
    Eigen::VectorXd timeS;        // K, empty without a time column
    Eigen::VectorXd referenceDps; // K, empty without a reference column
    Eigen::Index sampleCount = 0;
    std::size_t skippedLines = 0;
    std::vector<std::size_t> firstSkippedLineNumbers;
    int segmentCount = 1;
};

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

// Field f's place in a parsed row: gyros first, then time, then reference.
std::vector<std::size_t> rowSlots(const FileLayout& layout, const ColumnSelection& selection,
                                  std::size_t timeSlot, std::size_t referenceSlot) {
    std::vector<std::size_t> slots(layout.fieldCount, scan::kIgnoredField);
    for (std::size_t i = 0; i < selection.gyros.size(); ++i) {
        slots[selection.gyros[i]] = i;
    }
    if (selection.time) {
        slots[*selection.time] = timeSlot;
    }
    if (selection.reference) {
        slots[*selection.reference] = referenceSlot;
    }
    return slots;
}

// A data line the merge must judge, in line order among a piece's rows: a segment
// marker, a bad line or an overlong one.
struct PieceEvent {
    enum class Kind { SegmentMarker, BadLine, OverlongLine };
    Kind kind = Kind::BadLine;
    std::size_t rowsBefore = 0;                    // rows of the piece before this line
    std::size_t line = 0;                          // 0-based line within the piece
    int segment = 0;                               // SegmentMarker
    SegmentCause cause = SegmentCause::BoardReset; // SegmentMarker
    LineProblem problem;                           // BadLine; its text points into the piece
};

// What one thread made of a piece of whole lines: every content line that parsed, as a
// row, and the lines around them the merge must judge.
struct ParsedPiece {
    std::vector<double> rows;          // rowWidth values per row
    std::vector<std::size_t> rowLines; // 0-based line within the piece, per row
    std::vector<PieceEvent> events;
    std::size_t lineCount = 0;
};

// The threads to parse with: options.parseThreads, or one per core.
std::size_t parseThreadsOf(const CsvReadOptions& options) {
    const std::size_t threads = options.parseThreads != 0
                                    ? options.parseThreads
                                    : std::size_t{std::thread::hardware_concurrency()};
    return std::clamp<std::size_t>(threads, 1, kMaxCsvParseThreads);
}

// text split into up to `parts` runs of whole lines of about equal size (fewer when a run
// would be under kMinPieceBytes): each ends after a line break or at the end of text.
std::vector<std::string_view> splitAtLines(std::string_view text, std::size_t parts) {
    parts = std::clamp<std::size_t>(text.size() / kMinPieceBytes, 1, parts);
    std::vector<std::string_view> pieces;
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= parts && begin < text.size(); ++i) {
        std::size_t end = text.size();
        if (i < parts) {
            const std::size_t target = std::max(begin, text.size() * i / parts);
            const std::size_t lineBreak = text.find('\n', target);
            end = lineBreak == std::string_view::npos ? text.size() : lineBreak + 1;
        }
        pieces.push_back(text.substr(begin, end - begin));
        begin = end;
    }
    return pieces;
}

// Runs work(piece) for each piece, the first on this thread and the others on threads of
// their own, and returns the results in piece order.
template <typename Work>
auto forEachPiece(const std::vector<std::string_view>& pieces, const Work& work) {
    using Result = decltype(work(std::string_view{}));
    std::vector<std::future<Result>> others;
    for (std::size_t i = 1; i < pieces.size(); ++i) {
        others.push_back(
            std::async(std::launch::async, [&work, piece = pieces[i]] { return work(piece); }));
    }
    std::vector<Result> results;
    results.reserve(pieces.size());
    if (!pieces.empty()) {
        results.push_back(work(pieces.front()));
    }
    for (std::future<Result>& other : others) {
        results.push_back(other.get());
    }
    return results;
}

std::size_t countContentLinesInParallel(std::string_view text, std::string_view commentPrefix,
                                        std::size_t threads) {
    const std::vector<std::size_t> counts =
        forEachPiece(splitAtLines(text, threads), [commentPrefix](std::string_view piece) {
            return scan::countContentLines(piece, commentPrefix);
        });
    return std::accumulate(counts.begin(), counts.end(), std::size_t{0});
}

// Parses the data lines, one block of whole lines after another, each block in windows
// that the threads split between them at line breaks: every thread parses its piece into
// rows of its own, then the pieces are merged in line order, so segments, bad lines and
// time stamps are judged as by one thread reading the file from the top (the first bad
// line is the one reported). Storage is sized for the content lines counted (a text in
// memory) or estimated (a file) beforehand, so samples are written in place and the result
// needs no copy; skipped bad lines and an estimate's margin leave storage to trim (untouched,
// so not resident), and a file with more lines than estimated grows it.
class SampleParser {
public:
    SampleParser(const ReadPlan& plan, Eigen::Index capacity, ProgressReporter& progress,
                 const std::string& source, const CsvReadOptions& options)
        : plan_(plan)
        , source_(source)
        , options_(options)
        , progress_(progress)
        , gyroCount_(plan.selection.gyros.size())
        , referenceSlot_(gyroCount_ + (plan.selection.time ? 1 : 0))
        , rowWidth_(referenceSlot_ + 1)
        , parser_(plan.layout.delimiter,
                  rowSlots(plan.layout, plan.selection, gyroCount_, referenceSlot_))
        , threads_(parseThreadsOf(options))
        , capacity_(capacity)
        , nextLineNumber_(plan.layout.dataLineNumber) {
        resizeStorage(capacity);
    }

    // lines: whole lines, the first at byte blockOffset of the text. With several threads,
    // this one merges each window while the others parse the next (the merge writes every
    // sample into storage; between the parses it left the other threads idle, and this one
    // did 63 % of a 12 h file's parse).
    void parseBlock(std::string_view lines, std::size_t blockOffset) {
        std::future<std::vector<ParsedPiece>> parsing; // the window before, to merge
        for (std::size_t begin = 0; begin < lines.size();) {
            progress_.at(blockOffset + begin);
            const std::size_t lineBreak =
                lines.find('\n', std::min(lines.size(), begin + kParseWindowBytes));
            const std::size_t end =
                lineBreak == std::string_view::npos ? lines.size() : lineBreak + 1;
            const std::string_view window = lines.substr(begin, end - begin);
            if (threads_ == 1 || (!parsing.valid() && end == lines.size())) {
                // One window: nothing to merge while it is parsed (a file read in small
                // blocks, a short text), so no thread for it.
                mergeAll(parseWindow(window));
            } else {
                // A future's destructor waits for its window if a merge throws.
                std::future<std::vector<ParsedPiece>> next =
                    std::async(std::launch::async, [this, window] { return parseWindow(window); });
                if (parsing.valid()) {
                    mergeAll(parsing.get());
                }
                parsing = std::move(next);
            }
            begin = end;
        }
        if (parsing.valid()) {
            mergeAll(parsing.get());
        }
    }

    ParsedData finish() {
        progress_.finished();
        if (options_.segment && *options_.segment > data_.segmentCount) {
            throw CsvError(source_, 0, 0,
                           "segment " + std::to_string(*options_.segment) +
                               " asked for, the file has " + std::to_string(data_.segmentCount) +
                               " (the first, and one after each board reset or reopened port)");
        }
        if (data_.sampleCount < capacity_) { // skipped lines
            resizeStorage(data_.sampleCount);
        }
        return std::move(data_);
    }

private:
    // Runs on any thread, as parsePiece.
    std::vector<ParsedPiece> parseWindow(std::string_view window) const {
        return forEachPiece(splitAtLines(window, threads_),
                            [this](std::string_view piece) { return parsePiece(piece); });
    }

    void mergeAll(const std::vector<ParsedPiece>& pieces) {
        for (const ParsedPiece& piece : pieces) {
            merge(piece);
        }
    }

    // Runs on any thread: reads only the parser and the options.
    ParsedPiece parsePiece(std::string_view text) const {
        using Kind = PieceEvent::Kind;
        ParsedPiece piece;
        scan::LineCursor cursor(text, 0, 0);
        TextLine line;
        while (cursor.next(line)) {
            const std::size_t rowsBefore = piece.rowLines.size();
            if (line.text.size() > kMaxLineBytes) {
                piece.events.push_back({.kind = Kind::OverlongLine,
                                        .rowsBefore = rowsBefore,
                                        .line = line.number,
                                        .segment = 0,
                                        .cause = SegmentCause::BoardReset,
                                        .problem = {}});
                break; // the merge stops here
            }
            const LineKind kind = scan::classify(line.text, options_.commentPrefix);
            if (kind == LineKind::Comment) {
                const std::string_view comment =
                    trimBlanks(line.text).substr(options_.commentPrefix.size());
                if (const std::optional<int> number = segmentMarkerNumber(comment)) {
                    piece.events.push_back({.kind = Kind::SegmentMarker,
                                            .rowsBefore = rowsBefore,
                                            .line = line.number,
                                            .segment = *number,
                                            .cause = segmentMarkerCause(comment),
                                            .problem = {}});
                }
            } else if (kind == LineKind::Content) {
                piece.rows.resize(piece.rows.size() + rowWidth_);
                const LineProblem problem =
                    parser_.parse(line.text, piece.rows.data() + rowsBefore * rowWidth_);
                if (problem.kind == LineProblem::Kind::None) {
                    piece.rowLines.push_back(line.number);
                } else {
                    piece.rows.resize(rowsBefore * rowWidth_);
                    piece.events.push_back({.kind = Kind::BadLine,
                                            .rowsBefore = rowsBefore,
                                            .line = line.number,
                                            .segment = 0,
                                            .cause = SegmentCause::BoardReset,
                                            .problem = problem});
                }
            }
        }
        piece.lineCount = cursor.lineNumber();
        return piece;
    }

    // Takes a piece's rows and events in line order; the piece starts at nextLineNumber_.
    void merge(const ParsedPiece& piece) {
        std::size_t row = 0;
        const auto takeRowsUpTo = [&](std::size_t end) {
            for (; row < end; ++row) {
                if (inChosenSegment()) {
                    addSample(piece.rows.data() + row * rowWidth_,
                              nextLineNumber_ + piece.rowLines[row]);
                }
            }
        };
        for (const PieceEvent& event : piece.events) {
            takeRowsUpTo(event.rowsBefore);
            const std::size_t lineNumber = nextLineNumber_ + event.line;
            switch (event.kind) {
            case PieceEvent::Kind::OverlongLine:
                throw CsvError(source_, lineNumber, 0, overlongLineMessage());
            case PieceEvent::Kind::SegmentMarker:
                noteSegmentMarker(event.segment, event.cause, lineNumber);
                break;
            case PieceEvent::Kind::BadLine:
                if (inChosenSegment()) {
                    noteBadLine(event.problem, lineNumber);
                }
                break;
            }
        }
        takeRowsUpTo(piece.rowLines.size());
        nextLineNumber_ += piece.lineCount;
    }

    bool inChosenSegment() const { return segment_ == options_.segment.value_or(1); }

    // More data lines than estimated (a file whose later lines are shorter than its first
    // block's): half as much storage again, copied unless realloc can move its pages.
    void grow() {
        capacity_ += capacity_ / 2 + kMinGrowthSamples;
        resizeStorage(capacity_);
    }

    // Storage for `samples` samples, keeping those written: same rows, so Eigen resizes with
    // realloc, which keeps the data in place when it shrinks (a file's skipped lines and
    // estimate's margin) instead of copying it. Advised for huge pages each time: an
    // allocator that copies instead (the sanitizers') gives new memory.
    void resizeStorage(Eigen::Index samples) {
        data_.gyroDps.conservativeResize(static_cast<Eigen::Index>(gyroCount_), samples);
        data_.timeS.conservativeResize(plan_.selection.time ? samples : 0);
        data_.referenceDps.conservativeResize(plan_.selection.reference ? samples : 0);
        adviseHugePages(data_.gyroDps);
        adviseHugePages(data_.timeS);
        adviseHugePages(data_.referenceDps);
    }

    void noteSegmentMarker(int number, SegmentCause cause, std::size_t lineNumber) {
        if (!options_.segment) {
            throw CsvError(source_, lineNumber, 0,
                           segmentStartWords(cause, number) +
                               ": read one segment at a time (--segment N in vgyro-cli, "
                               "'segment' in the column mapping)");
        }
        segment_ = number;
        data_.segmentCount = std::max(data_.segmentCount, number);
    }

    void noteBadLine(const LineProblem& problem, std::size_t lineNumber) {
        if (options_.badLines != CsvReadOptions::BadLinePolicy::Skip) {
            throw lineError(source_, lineNumber, plan_.layout.fieldCount, problem);
        }
        ++data_.skippedLines;
        if (data_.firstSkippedLineNumbers.size() < kMaxReportedSkippedLines) {
            data_.firstSkippedLineNumbers.push_back(lineNumber);
        }
    }

    void addSample(const double* row, std::size_t lineNumber) {
        if (data_.sampleCount == capacity_) {
            grow();
        }
        const Eigen::Index k = data_.sampleCount++;
        if (const auto& timeColumn = plan_.selection.time) {
            const double timeS = row[gyroCount_];
            const bool skipBadLines = options_.badLines == CsvReadOptions::BadLinePolicy::Skip;
            if (!skipBadLines && k > 0 && !(timeS > data_.timeS[k - 1])) {
                throw CsvError(source_, lineNumber, *timeColumn + 1,
                               "time stamps not increasing: " + shortestNumberText(timeS) +
                                   " s after " + shortestNumberText(data_.timeS[k - 1]) +
                                   " s at line " + std::to_string(previousTimeLine_));
            }
            data_.timeS[k] = timeS;
            previousTimeLine_ = lineNumber;
        }
        std::copy_n(row, gyroCount_, data_.gyroDps.col(k).data());
        if (plan_.selection.reference) {
            data_.referenceDps[k] = row[referenceSlot_];
        }
    }

    const ReadPlan& plan_;
    const std::string& source_;
    const CsvReadOptions& options_;
    ProgressReporter& progress_;
    const std::size_t gyroCount_; // also the time slot of a row
    const std::size_t referenceSlot_;
    const std::size_t rowWidth_;
    const scan::DataLineParser parser_;
    const std::size_t threads_;
    Eigen::Index capacity_;
    ParsedData data_;
    std::size_t nextLineNumber_;
    std::size_t previousTimeLine_ = 0;
    int segment_ = 1; // the segment of the lines being read
};

TimingFindings csvTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz,
                         const std::string& source) {
    try {
        return analyseTiming(timeS, givenFsHz);
    } catch (const TimingError& error) {
        throw CsvError(source, 0, 0, error.what());
    }
}

CsvReadResult assembleResult(const ReadPlan& plan, ParsedData data, const std::string& source,
                             const CsvReadOptions& options) {
    const ColumnSelection& selection = plan.selection;
    const Eigen::Index sampleCount = data.sampleCount;
    if (sampleCount == 0) {
        throw CsvError(source, 0, 0,
                       data.skippedLines == 0 ? "no data lines"
                                              : "no data lines (bad lines skipped: " +
                                                    std::to_string(data.skippedLines) + ")");
    }
    const TimingFindings timing = selection.time ? csvTiming(data.timeS, plan.givenFsHz, source)
                                                 : TimingFindings{*plan.givenFsHz};

    CsvReadResult result;
    Recording& recording = result.recording;
    recording.fsHz = timing.fsHz;
    recording.ratesDps = std::move(data.gyroDps);
    applyCalibration(recording.ratesDps, options.scale, options.offset);
    if (selection.time) {
        recording.timeS = std::move(data.timeS);
        recording.timeS.compact(timing.fsHz); // most logs are sampled evenly: 8 bytes a sample less
    } else {
        recording.timeS = Recording::uniformTimeS(sampleCount, timing.fsHz);
    }
    if (selection.reference) {
        recording.referenceDps = std::move(data.referenceDps);
    }
    recording.channelNames = channelNamesOf(plan.layout, selection.gyros);
    recording.provenance = "csv:" + source;
    try {
        recording.validate();
    } catch (const std::invalid_argument& error) { // a scale that overflows to infinity
        throw CsvError(source, 0, 0, error.what());
    }

    CsvReport& report = result.report;
    report.dataLines = static_cast<std::size_t>(sampleCount);
    report.skippedLines = data.skippedLines;
    report.firstSkippedLineNumbers = std::move(data.firstSkippedLineNumbers);
    report.timeGaps = timing.gaps;
    report.nonMonotonicSteps = timing.nonMonotonicSteps;
    report.maxTimeJitterS = timing.maxJitterS;
    report.fsHz = timing.fsHz;
    report.fsEstimated = timing.fsEstimated;
    report.delimiter = plan.layout.delimiter;
    report.hasHeader = plan.layout.hasHeader;
    report.columnNames = plan.layout.names;
    report.timeColumn = oneBased(selection.time);
    report.referenceColumn = oneBased(selection.reference);
    report.gyroColumns = oneBased(selection.gyros);
    report.segmentCount = data.segmentCount;
    report.segment = options.segment.value_or(1);
    return result;
}

// The start of the file in whole lines, enough for the layout detection: kDetectionLines
// content lines, or the whole file.
std::string readHead(const TextFile& file, const CsvReadOptions& options) {
    for (std::size_t bytes = options.fileBlockBytes;; bytes *= 2) {
        std::string head(bytes, '\0');
        head.resize(file.readAt(0, head.data(), bytes));
        const std::size_t wholeLines = head.rfind('\n') + 1; // npos + 1 = 0: no whole line yet
        if (head.size() - wholeLines > kMaxLineBytes) {
            throw CsvError(
                file.path(),
                static_cast<std::size_t>(std::count(
                    head.begin(), head.begin() + static_cast<std::ptrdiff_t>(wholeLines), '\n')) +
                    1,
                0, overlongLineMessage());
        }
        if (head.size() < bytes) {
            return head;
        }
        head.resize(wholeLines);
        if (scan::countContentLines(head, options.commentPrefix) >= kDetectionLines) {
            return head;
        }
    }
}

// The data lines of a file of fileBytes whose start is head (whole lines, as readHead gives
// it): counted when the head is the whole file, else the head's data lines per byte over the
// file, with a margin (more lines than that grow the storage as they come).
Eigen::Index estimatedDataLines(std::string_view head, const ReadPlan& plan, std::size_t fileBytes,
                                const CsvReadOptions& options) {
    const std::string_view data = head.substr(std::min(head.size(), plan.layout.dataOffset));
    const std::size_t headLines =
        countContentLinesInParallel(data, options.commentPrefix, parseThreadsOf(options));
    if (head.size() >= fileBytes || data.empty()) {
        return static_cast<Eigen::Index>(headLines);
    }
    const double linesPerByte = static_cast<double>(headLines) / static_cast<double>(data.size());
    const double restBytes = static_cast<double>(fileBytes - head.size());
    return static_cast<Eigen::Index>(headLines) +
           static_cast<Eigen::Index>(
               std::ceil(restBytes * linesPerByte * (1.0 + kLineEstimateMargin))) +
           kMinGrowthSamples;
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

std::string_view delimiterName(Delimiter delimiter) {
    switch (delimiter) {
    case Delimiter::Comma:
        return "comma";
    case Delimiter::Semicolon:
        return "semicolon";
    case Delimiter::Tab:
        return "tab";
    case Delimiter::Whitespace:
        return "whitespace";
    }
    return "comma";
}

std::optional<Delimiter> delimiterFromName(std::string_view name) {
    for (const Delimiter d :
         {Delimiter::Comma, Delimiter::Semicolon, Delimiter::Tab, Delimiter::Whitespace}) {
        if (delimiterName(d) == name) {
            return d;
        }
    }
    return std::nullopt;
}

CsvLayout detectCsvLayout(std::string_view head, const std::string& sourceName,
                          const CsvReadOptions& options) {
    if (hasCrLineEnds(head)) {
        std::string lfHead(head);
        crToLf(lfHead.data(), lfHead.size());
        return detectCsvLayout(lfHead, sourceName, options);
    }
    checkEncoding(head, sourceName);
    const std::size_t bodyOffset = head.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
    const FileLayout layout =
        detectLayout(scanPrelude(head, bodyOffset, sourceName, options), sourceName, options);
    return {layout.delimiter, layout.hasHeader, layout.names, layout.fieldCount,
            layout.dataLineNumber};
}

CsvReadResult parseCsv(std::string_view text, const std::string& sourceName,
                       const CsvReadOptions& options) {
    if (hasCrLineEnds(text)) {
        std::string lfText(text);
        crToLf(lfText.data(), lfText.size());
        return parseCsv(lfText, sourceName, options);
    }
    const ReadPlan plan = planRead(text, sourceName, options);
    const std::string_view data = text.substr(plan.layout.dataOffset);
    ProgressReporter progress(options, text.size(), sourceName);
    SampleParser parser(plan,
                        static_cast<Eigen::Index>(countContentLinesInParallel(
                            data, options.commentPrefix, parseThreadsOf(options))),
                        progress, sourceName, options);
    parser.parseBlock(data, plan.layout.dataOffset);
    return assembleResult(plan, parser.finish(), sourceName, options);
}

CsvReadResult readCsvFile(const std::string& path, const CsvReadOptions& options) {
    const TextFile file(path);
    if (!file.isRegular()) { // its size is not known beforehand
        return parseCsv(file.readAll(), path, options);
    }
    if (options.fileBlockBytes == 0) {
        throw CsvError(path, 0, 0, "the read block size must be > 0 bytes");
    }
    const std::string head = readHead(file, options);
    const ReadPlan plan = planRead(head, path, options);
    ProgressReporter progress(options, file.sizeBytes(), path);
    // One pass: the samples go straight into storage of about their final size, estimated
    // from the head (a growing buffer would need its old and its new copy at once; counting
    // the lines first read the whole file twice).
    SampleParser parser(plan, estimatedDataLines(head, plan, file.sizeBytes(), options), progress,
                        path, options);
    std::string_view lines;
    for (LineBlocks blocks(file, plan.layout.dataOffset, options.fileBlockBytes,
                           plan.layout.dataLineNumber);
         blocks.next(lines);) {
        parser.parseBlock(lines, blocks.offset());
    }
    return assembleResult(plan, parser.finish(), path, options);
}

} // namespace vgyro
