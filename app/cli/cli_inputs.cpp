#include "app/cli/cli_inputs.hpp"

#include "core/io/csv_reader.hpp"
#include "core/io/file_identity.hpp"
#include "core/io/mat_file.hpp"
#include "core/io/noise_header.hpp"
#include "core/io/recording_columns.hpp"
#include "core/io/text_format.hpp"
#include "core/model/units.hpp"
#include "core/stream/capture_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace vgyro::cli {

namespace {

std::vector<double> perGyro(const std::vector<double>& values, int gyroCount,
                            const std::string& what) {
    if (values.size() == 1) {
        return std::vector<double>(static_cast<std::size_t>(gyroCount), values.front());
    }
    if (static_cast<int>(values.size()) != gyroCount) {
        throw std::invalid_argument(what + ": give one value or " + std::to_string(gyroCount) +
                                    " (one per gyro), got " + std::to_string(values.size()));
    }
    return values;
}

// "--time-column 0" and the like: the core's reason, with the option named.
ColumnRef columnRef(const std::string& text, const std::string& option) {
    try {
        if (!text.empty() && std::all_of(text.begin(), text.end(), ::isdigit)) {
            return ColumnRef::byIndex(static_cast<std::size_t>(parseInteger(text, option)));
        }
        return ColumnRef::byName(text);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(option + ": " + error.what());
    }
}

// NAME|INDEX|none; unset: detected.
ColumnChoice columnChoice(const Arguments& args, const std::string& name) {
    const auto text = args.value(name);
    if (!text) {
        return DetectColumn{};
    }
    if (*text == "none") {
        return NoColumn{};
    }
    return columnRef(*text, "--" + name);
}

void readColumnOptions(const Arguments& args, ColumnChoice& time, std::vector<ColumnRef>& gyros,
                       ColumnChoice& reference) {
    time = columnChoice(args, "time-column");
    reference = columnChoice(args, "reference-column");
    if (const auto list = args.value("gyro-columns")) {
        std::stringstream items(*list);
        std::string item;
        while (std::getline(items, item, ',')) {
            gyros.push_back(columnRef(item, "--gyro-columns"));
        }
    }
}

std::optional<double> fsOption(const Arguments& args) {
    if (const auto fs = args.value("fs")) {
        return parseNumber(*fs, "--fs");
    }
    return std::nullopt;
}

std::vector<double> numberListOption(const Arguments& args, const std::string& name) {
    const auto list = args.value(name);
    return list ? parseNumberList(*list, "--" + name) : std::vector<double>{};
}

// Options of one file format given for a file of the other are a mistake, not a no-op.
void rejectOptions(const Arguments& args, std::initializer_list<const char*> names,
                   const std::string& format) {
    for (const char* name : names) {
        if (args.has(name)) {
            throw std::invalid_argument(std::string("--") + name + " applies to " + format +
                                        " files only");
        }
    }
}

std::optional<Delimiter> delimiterOption(const Arguments& args) {
    const auto text = args.value("delimiter");
    if (!text) {
        return std::nullopt;
    }
    const auto delimiter = delimiterFromName(*text);
    if (!delimiter) {
        throw std::invalid_argument(
            "--delimiter: expected comma, semicolon, tab or whitespace, got '" + *text + "'");
    }
    return delimiter;
}

std::optional<bool> yesNoOption(const Arguments& args, const std::string& name) {
    const auto text = args.value(name);
    if (!text) {
        return std::nullopt;
    }
    if (*text == "yes" || *text == "no") {
        return *text == "yes";
    }
    throw std::invalid_argument("--" + name + ": expected yes or no, got '" + *text + "'");
}

void addGapWarning(std::size_t timeGaps, std::vector<std::string>& warnings) {
    if (timeGaps > 0) {
        warnings.push_back(std::to_string(timeGaps) +
                           " gaps in the time stamps (steps > 1.5 sample periods)");
    }
}

// Files above this size show their progress on a terminal.
constexpr std::uintmax_t kProgressMinBytes = 50U << 20U;

// "reading FILE: 42%" on stderr, rewritten in place as the percentage grows.
class TerminalProgress {
public:
    explicit TerminalProgress(std::string path)
        : path_(std::move(path)) {}

    bool operator()(std::size_t bytesDone, std::size_t bytesTotal) {
        const auto percent =
            static_cast<int>(100.0 * static_cast<double>(bytesDone) /
                             static_cast<double>(std::max<std::size_t>(bytesTotal, 1)));
        if (percent != shownPercent_) {
            shownPercent_ = percent;
            std::cerr << "\rreading " << path_ << ": " << percent << '%'
                      << (percent >= 100 ? "\n" : "") << std::flush;
        }
        return true;
    }
    // Ends the progress line, so an error message starts on a line of its own.
    void interrupted() const {
        if (shownPercent_ >= 0 && shownPercent_ < 100) {
            std::cerr << '\n';
        }
    }

private:
    std::string path_;
    int shownPercent_ = -1;
};

bool showsProgress(const std::string& path) {
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    return !error && bytes > kProgressMinBytes && ::isatty(STDERR_FILENO) == 1;
}

CsvReadOptions csvOptions(const Arguments& args) {
    CsvReadOptions options;
    options.delimiter = delimiterOption(args);
    options.hasHeader = yesNoOption(args, "header");
    options.commentPrefix = args.value("comment").value_or(options.commentPrefix);
    readColumnOptions(args, options.timeColumn, options.gyroColumns, options.referenceColumn);
    options.fsHz = fsOption(args);
    options.scale = numberListOption(args, "scale");
    options.offset = numberListOption(args, "offset");
    if (args.has("skip-bad-lines")) {
        options.badLines = CsvReadOptions::BadLinePolicy::Skip;
    }
    if (const auto segment = args.value("segment")) {
        const long long number = parseInteger(*segment, "--segment");
        if (number < 1 || number > std::numeric_limits<int>::max()) {
            throw std::invalid_argument("--segment: expected 1 or more, got " + *segment);
        }
        options.segment = static_cast<int>(number);
    }
    return options;
}

// What --skip-bad-lines dropped and how regular the kept time stamps are.
void addSkipNotes(const CsvReport& report, std::vector<std::string>& notes) {
    std::string lines;
    for (const std::size_t l : report.firstSkippedLineNumbers) {
        lines += (lines.empty() ? "" : ", ") + std::to_string(l);
    }
    notes.push_back(std::to_string(report.skippedLines) + " bad lines skipped" +
                    (lines.empty() ? "" : " (first: " + lines + ")"));
    if (report.timeColumn) {
        notes.push_back("time stamps: " + std::to_string(report.timeGaps) +
                        " gaps (steps > 1.5 sample periods), " +
                        std::to_string(report.nonMonotonicSteps) +
                        " steps not increasing, max jitter " +
                        shortestNumberText(report.maxTimeJitterS) + " s");
    }
}

LoadedRecording loadCsv(const std::string& path, const Arguments& args) {
    rejectOptions(args, {"mat-var", "samples-in", "simulink"}, ".mat");
    CsvReadOptions options = csvOptions(args);
    TerminalProgress progress(path);
    if (showsProgress(path)) {
        options.progress = std::ref(progress);
    }
    CsvReadResult result = [&] {
        try {
            return readCsvFile(path, options);
        } catch (...) {
            progress.interrupted();
            throw;
        }
    }();
    LoadedRecording loaded{std::move(result.recording), readHeaderParameters(path), {}, {}};
    if (result.report.segmentCount > 1) {
        loaded.notes.push_back("segment " + std::to_string(result.report.segment) + " of " +
                               std::to_string(result.report.segmentCount) + " (" +
                               std::to_string(result.report.segmentCount - 1) +
                               (result.report.segmentCount == 2
                                    ? " board reset or reopened port)"
                                    : " board resets or reopened ports)"));
    }
    if (args.has("skip-bad-lines")) {
        addSkipNotes(result.report, loaded.notes);
    } else {
        addGapWarning(result.report.timeGaps, loaded.warnings);
    }
    return loaded;
}

MatOrientation orientationOption(const Arguments& args) {
    const auto samplesIn = args.value("samples-in");
    if (!samplesIn) {
        return MatOrientation::Auto;
    }
    if (*samplesIn == "rows" || *samplesIn == "columns") {
        return *samplesIn == "rows" ? MatOrientation::SamplesInRows
                                    : MatOrientation::SamplesInColumns;
    }
    throw std::invalid_argument("--samples-in: expected rows or columns, got '" + *samplesIn + "'");
}

LoadedRecording loadMat(const std::string& path, const Arguments& args) {
    rejectOptions(args, {"delimiter", "header", "comment", "skip-bad-lines", "segment"}, "CSV");
    MatReadOptions options;
    options.variable = args.value("mat-var");
    options.orientation = orientationOption(args);
    options.simulinkLayout = yesNoOption(args, "simulink");
    options.fsHz = fsOption(args);
    readColumnOptions(args, options.timeColumn, options.gyroColumns, options.referenceColumn);
    options.scale = numberListOption(args, "scale");
    options.offset = numberListOption(args, "offset");
    MatReadResult result = readMatFile(path, options);
    LoadedRecording loaded{std::move(result.recording), {}, {}, {}};
    addGapWarning(result.report.timeGaps, loaded.warnings);
    return loaded;
}

// A raw capture of live frames (--format SPEC), read through the live frame parser.
LoadedRecording loadCapture(const std::string& path, const std::string& spec,
                            const Arguments& args) {
    rejectOptions(args, {"delimiter", "header", "comment", "skip-bad-lines", "segment"}, "CSV");
    rejectOptions(args, {"mat-var", "samples-in", "simulink"}, ".mat");
    for (const char* name : {"time-column", "reference-column", "gyro-columns"}) {
        if (args.has(name)) {
            throw std::invalid_argument(std::string("--") + name +
                                        " does not apply to a raw capture: --format says "
                                        "which field is which");
        }
    }
    CaptureReadResult result = readCapture(path, FrameFormat::parse(spec), fsOption(args));
    const std::vector<double> scale = numberListOption(args, "scale");
    const std::vector<double> offset = numberListOption(args, "offset");
    if (const auto problem = calibrationProblem(
            scale, offset, static_cast<std::size_t>(result.recording.gyroCount()))) {
        throw std::invalid_argument(path + ": " + *problem);
    }
    applyCalibration(result.recording.ratesDps, scale, offset);
    result.recording.validate();
    LoadedRecording loaded{std::move(result.recording), {}, {}, {}};
    loaded.notes.push_back("capture: " + describeParserStats(result.stats));
    if (!result.lastProblem.empty()) {
        loaded.notes.push_back("capture: last problem at " + result.lastProblem);
    }
    return loaded;
}

} // namespace

bool hasMatExtension(const std::string& path) {
    const std::string extension = std::filesystem::path(path).extension().string();
    return extension.size() == 4 &&
           std::equal(extension.begin(), extension.end(), ".mat", [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(a)) == b;
           });
}

std::vector<std::string> arrayHeaderLines(const GyroArrayModel& array) {
    return noiseHeaderLines(array);
}

std::vector<OptionSpec> inputOptionSpecs() {
    return {{"format", "SPEC",
             "read FILE as a raw capture of live frames in this frame format (see stream "
             "--help); prints the frame counts"},
            {"delimiter", "comma|semicolon|tab|whitespace",
             "CSV: field separator (default: detected from the first lines)"},
            {"header", "yes|no", "CSV: the first line names the columns (default: detected)"},
            {"comment", "PREFIX", "CSV: lines starting with PREFIX are comments (default #)"},
            {"time-column", "NAME|INDEX|none",
             "time column [s] (default: detected from the header; none: use --fs)"},
            {"reference-column", "NAME|INDEX|none",
             "reference (true rate) column [deg/s] (default: detected from the header)"},
            {"gyro-columns", "LIST",
             "gyro columns by name or 1-based index, comma-separated (default: the others)"},
            {"fs", "HZ", "sample rate [Hz]; needed without a time column, else checked"},
            {"scale", "LIST", "rate_dps = raw * scale + offset; one value or one per gyro"},
            {"offset", "LIST", "offset [deg/s] added after scaling; one value or one per gyro"},
            {"skip-bad-lines", "",
             "CSV: skip bad lines instead of stopping; prints their count and the timing"},
            {"segment", "N",
             "CSV: read segment N (1-based) of a recording with board resets or reopened "
             "ports ('# segment N:' lines, where the time may start again; default: refuse "
             "such a file)"},
            {"mat-var", "NAME", ".mat: variable or struct field (default: the only matrix)"},
            {"samples-in", "rows|columns", ".mat: how samples are stored (default: longer side)"},
            {"simulink", "yes|no", ".mat: column 1 is time (default: detected)"}};
}

std::vector<OptionSpec> arrayOptionSpecs() {
    return {{"arw", "LIST", "angle random walk [deg/sqrt(h)], one value or one per gyro"},
            {"rrw", "LIST", "rate random walk [deg/h/sqrt(h)], one value or one per gyro"},
            {"corr", "RHO", "equal ARW correlation between all gyros (-1/(N-1) < rho < 1)"}};
}

std::vector<OptionSpec> filterOptionSpecs() {
    return {{"init", "zero|first",
             "initial state: first (rate = mean of the first sample, default) or zero (paper)"},
            {"p0-bias", "VAR", "initial bias variance [(deg/s)^2] (default 1)"},
            {"p0-rate", "VAR", "initial rate variance [(deg/s)^2] (default 100)"},
            {"no-fast-path", "", "always run the time-varying filter (no steady-state form)"}};
}

std::vector<OptionSpec> referenceOptionSpecs() {
    return {{"reference", "SPEC",
             "true rate: column | none | const:V | sine:A,F[,PHASE_DEG[,OFFSET]] | "
             "fitted-sine[:FMIN,FMAX] (deg/s, Hz; default: the file's reference column if any)"},
            {"span", "T0:T1", "statistics over this time span [s] only"}};
}

std::vector<OptionSpec> join(std::initializer_list<std::vector<OptionSpec>> groups) {
    std::vector<OptionSpec> all;
    for (const auto& g : groups) {
        all.insert(all.end(), g.begin(), g.end());
    }
    return all;
}

void refuseOverwritingInput(const std::string& output, const std::string& what,
                            const std::vector<std::string>& inputs) {
    for (const std::string& input : inputs) {
        if (isSameFile(output, input)) {
            throw std::invalid_argument(what + " " + output + ": that is the input '" + input +
                                        "'; refusing to overwrite it (write to another file)");
        }
    }
}

std::optional<std::string> outputPath(const Arguments& args, const std::string& option,
                                      const std::vector<std::string>& inputs) {
    const std::optional<std::string> output = args.value(option);
    if (output) {
        refuseOverwritingInput(*output, option == "output" ? "-o" : "--" + option, inputs);
    }
    return output;
}

LoadedRecording loadRecording(const std::string& path, const Arguments& args) {
    if (const auto spec = args.value("format")) {
        return loadCapture(path, *spec, args);
    }
    return hasMatExtension(path) ? loadMat(path, args) : loadCsv(path, args);
}

void printLoadMessages(const std::string& path, const LoadedRecording& loaded) {
    for (const std::string& note : loaded.notes) {
        std::cerr << "vgyro-cli: " << path << ": " << note << '\n';
    }
    for (const std::string& warning : loaded.warnings) {
        std::cerr << "vgyro-cli: warning: " << path << ": " << warning << '\n';
    }
}

GyroArrayModel arrayModel(const Arguments& args, int gyroCount, double fsHz,
                          const HeaderParameters& header) {
    // Each value from its option, else from the file's header; errors name where it was.
    struct Values {
        std::vector<double> perGyro;
        std::string source; // "--arw" or "header line '# arw_deg_per_sqrt_h=...'"
    };
    const auto values = [&](const std::string& option, const char* key) -> Values {
        if (const auto v = args.value(option)) {
            return {perGyro(parseNumberList(*v, "--" + option), gyroCount, "--" + option),
                    "--" + option};
        }
        if (header.count(key) > 0) {
            return {headerNumbersPerGyro(header, key, gyroCount), headerLineText(header, key)};
        }
        throw std::invalid_argument("no noise parameters: give --" + option +
                                    " (the file's header has no " + key + ")");
    };
    const Values arw = values("arw", kArwHeaderKey);
    const Values rrw = values("rrw", kRrwHeaderKey);
    std::vector<GyroNoise> gyros;
    for (int i = 0; i < gyroCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!(arw.perGyro[k] > 0.0)) {
            throw std::invalid_argument(arw.source + ": gyro " + std::to_string(i + 1) +
                                        ": ARW must be > 0");
        }
        if (!(rrw.perGyro[k] >= 0.0)) {
            throw std::invalid_argument(rrw.source + ": gyro " + std::to_string(i + 1) +
                                        ": RRW must be >= 0");
        }
        gyros.push_back(
            {units::arwToDpsPerSqrtHz(arw.perGyro[k]), units::rrwToDpsPerSqrtS(rrw.perGyro[k])});
    }

    std::optional<Eigen::MatrixXd> correlation;
    if (const auto rho = args.value("corr")) {
        const double r = parseNumber(*rho, "--corr");
        correlation = Eigen::MatrixXd::Constant(gyroCount, gyroCount, r);
        correlation->diagonal().setOnes();
    } else if (header.count(kCorrelationHeaderKey) > 0) {
        correlation = correlationFromHeader(header, gyroCount);
    }
    return GyroArrayModel(std::move(gyros), fsHz, correlation);
}

FilterOptions filterOptions(const Arguments& args) {
    FilterOptions options;
    if (const auto init = args.value("init")) {
        if (*init == "zero") {
            options.initialState = InitialStateMode::Zero;
        } else if (*init == "first") {
            options.initialState = InitialStateMode::FirstSample;
        } else {
            throw std::invalid_argument("--init: expected zero or first, got '" + *init + "'");
        }
    }
    if (const auto v = args.value("p0-bias")) {
        options.initialBiasVarianceDps2 = parseNumber(*v, "--p0-bias");
    }
    if (const auto v = args.value("p0-rate")) {
        options.initialRateVarianceDps2 = parseNumber(*v, "--p0-rate");
    }
    options.steadyStateFastPath = !args.has("no-fast-path");
    validate(options);
    return options;
}

ReferenceSignal referenceSignal(const Arguments& args, const Recording& recording) {
    const auto spec = args.value("reference");
    if (!spec) {
        return recording.referenceDps ? ReferenceSignal::recordingColumn()
                                      : ReferenceSignal::none();
    }
    if (*spec == "column") {
        if (!recording.referenceDps) {
            throw std::invalid_argument("--reference column: the file has no reference column");
        }
        return ReferenceSignal::recordingColumn();
    }
    if (*spec == "none") {
        return ReferenceSignal::none();
    }
    if (spec->rfind("const:", 0) == 0) {
        return ReferenceSignal::constant(parseNumber(spec->substr(6), "--reference const"));
    }
    if (spec->rfind("fitted-sine", 0) == 0) {
        const FrequencyRange fallback = defaultSineSearchRange(recording.fsHz);
        const std::vector<double> range =
            spec->size() > 12 ? parseNumberList(spec->substr(12), "--reference fitted-sine")
                              : std::vector<double>{fallback.minHz, fallback.maxHz};
        if (range.size() != 2) {
            throw std::invalid_argument("--reference fitted-sine:FMIN,FMAX takes two frequencies");
        }
        return fittedSineReference(recording, range[0], range[1]);
    }
    if (spec->rfind("sine:", 0) == 0) {
        const std::vector<double> p = parseNumberList(spec->substr(5), "--reference sine");
        if (p.size() < 2 || p.size() > 4 || !(p[1] > 0.0)) {
            throw std::invalid_argument(
                "--reference sine:A,F[,PHASE_DEG[,OFFSET]] needs amplitude and frequency > 0");
        }
        return ReferenceSignal::sine(p[0], p[1],
                                     p.size() > 2 ? p[2] * std::numbers::pi / 180.0 : 0.0,
                                     p.size() > 3 ? p[3] : 0.0);
    }
    throw std::invalid_argument(
        "--reference: expected column, none, const:V, sine:A,F or fitted-sine, got '" + *spec +
        "'");
}

std::optional<SampleSpan> sampleSpan(const Arguments& args, const Recording& recording) {
    const auto spec = args.value("span");
    if (!spec) {
        return std::nullopt;
    }
    const auto colon = spec->find(':');
    if (colon == std::string::npos) {
        throw std::invalid_argument("--span: expected T0:T1 in seconds, got '" + *spec + "'");
    }
    return sampleSpanForTime(recording.timeS, parseNumber(spec->substr(0, colon), "--span start"),
                             parseNumber(spec->substr(colon + 1), "--span end"));
}

} // namespace vgyro::cli
