// allan: noise identification from a static recording (docs/model.md, "Noise identification").
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/analysis/allan.hpp"
#include "core/analysis/fused_allan.hpp"
#include "core/analysis/noise_fit.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/table.hpp"
#include "core/model/units.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

std::vector<OptionSpec> allanOptions() {
    return join({{{"points-per-decade", "N", "cluster sizes per decade of tau (default 10)"},
                  {"taus", "LIST", "explicit cluster times [s] instead of the log spacing"},
                  {"slope-tolerance", "X",
                   "max distance of the local log-log slope from -1/2 or +1/2 (default 0.15)"},
                  {"arw-region", "T0:T1", "fit the -1/2 line over these taus [s] only"},
                  {"rrw-region", "T0:T1", "fit the +1/2 line over these taus [s] only"},
                  {"curves", "FILE", "write tau_s and every ADEV with its bounds as CSV"},
                  {"fused", "",
                   "also the curves of both models' fused outputs (direct at --q, "
                   "differencing), with --arw/--rrw/--corr or else the noise fitted here"},
                  {"q", "Q", "q_omega [deg/h] of the direct model for --fused"},
                  {"csv", "", "print the tables as CSV"},
                  {"help", "", "show this help"}},
                 inputOptionSpecs(),
                 arrayOptionSpecs(),
                 filterOptionSpecs()});
}

std::optional<TauBounds> tauBounds(const Arguments& args, const std::string& option) {
    const auto spec = args.value(option);
    if (!spec) {
        return std::nullopt;
    }
    const auto colon = spec->find(':');
    if (colon == std::string::npos) {
        throw std::invalid_argument("--" + option + ": expected T0:T1 in seconds, got '" + *spec +
                                    "'");
    }
    return TauBounds{parseNumber(spec->substr(0, colon), "--" + option + " start"),
                     parseNumber(spec->substr(colon + 1), "--" + option + " end")};
}

AllanOptions curveOptions(const Arguments& args) {
    AllanOptions options;
    options.pointsPerDecade = static_cast<int>(
        parseInteger(args.value("points-per-decade").value_or("10"), "--points-per-decade"));
    if (const auto taus = args.value("taus")) {
        options.tausS = parseNumberList(*taus, "--taus");
    }
    return options;
}

// sampleCount: the record's, for the RRW line's uncertainty.
NoiseFitOptions fitOptions(const Arguments& args, long long sampleCount) {
    NoiseFitOptions options;
    options.sampleCount = sampleCount;
    if (const auto tolerance = args.value("slope-tolerance")) {
        options.slopeTolerance = parseNumber(*tolerance, "--slope-tolerance");
    }
    options.arwRegion = tauBounds(args, "arw-region");
    options.rrwRegion = tauBounds(args, "rrw-region");
    return options;
}

// The first line that is neither blank nor a "#" comment, trimmed.
std::string firstContentLine(std::istream& in) {
    std::string line;
    while (std::getline(in, line)) {
        const auto begin = line.find_first_not_of(" \t\r");
        if (begin != std::string::npos && line[begin] != '#') {
            return line.substr(begin, line.find_last_not_of(" \t\r") - begin + 1);
        }
    }
    return {};
}

bool isSingleField(const std::string& line) {
    return !line.empty() && line.find_first_of(",; \t") == std::string::npos;
}

struct SingleChannel {
    std::string name;
    Eigen::VectorXd rateDps;
};

// A file with one rate per line (an optional header line naming it, "#" comments): the
// array reader needs at least 2 gyro columns, so one channel is read here. nullopt when
// the file has more than one field per line.
std::optional<SingleChannel> readSingleChannel(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::invalid_argument("cannot open '" + path + "'");
    }
    std::string line = firstContentLine(in);
    if (!isSingleField(line)) {
        return std::nullopt;
    }
    SingleChannel channel{"gyro1", {}};
    std::vector<double> rates;
    char* end = nullptr;
    std::strtod(line.c_str(), &end);
    if (end != line.c_str() + line.size()) { // not a number: the header
        channel.name = line;
    } else {
        rates.push_back(parseNumber(line, path + ": rate"));
    }
    while (!(line = firstContentLine(in)).empty()) {
        rates.push_back(parseNumber(line, path + ": rate"));
    }
    channel.rateDps =
        Eigen::Map<const Eigen::VectorXd>(rates.data(), static_cast<Eigen::Index>(rates.size()));
    return channel;
}

std::string regionText(const TauRegion& region) {
    std::ostringstream text;
    text << region.minTauS << " .. " << region.maxTauS << " s (" << region.pointCount << ")";
    return text.str();
}

Table fitTable(const std::string& title, const std::vector<ChannelAllanCurve>& curves,
               const NoiseFitOptions& options) {
    Table table(title, {{"channel"},
                        {"ARW [deg/sqrt(h)]", 4},
                        {"RRW [deg/h/sqrt(h)]", 4},
                        {"RRW 1-sigma [deg/h/sqrt(h)]", 2},
                        {"bias instability [deg/h]", 4},
                        {"bias instability is"},
                        {"ARW [(deg/s)/sqrt(Hz)]", 4},
                        {"RRW [(deg/s)/sqrt(s)]", 4},
                        {"ARW region"},
                        {"RRW region"},
                        {"BI at tau [s]", 4}});
    std::vector<std::string> missingRrw;
    bool anyUpperBound = false;
    for (const ChannelAllanCurve& channel : curves) {
        const NoiseFit fit = fitNoise(channel.curve, options);
        const std::optional<double> rrwSigma =
            fit.rrw && fit.rrw->relativeUncertainty
                ? std::optional<double>(*fit.rrw->relativeUncertainty *
                                        fit.rrw->rrwDegPerHourPerSqrtHour)
                : std::nullopt;
        const auto& bias = fit.biasInstability;
        anyUpperBound = anyUpperBound || (bias && bias->upperBound);
        table.addRow({channel.label, fit.arw ? fit.arw->arwDegPerSqrtHour : kNone,
                      fit.rrw ? fit.rrw->rrwDegPerHourPerSqrtHour : kNone, rrwSigma.value_or(kNone),
                      bias ? bias->biasInstabilityDegPerHour : kNone,
                      std::string(!bias              ? "-"
                                  : bias->upperBound ? "upper bound"
                                                     : "flat floor"),
                      fit.arw ? fit.arw->arwDpsPerSqrtHz : kNone,
                      fit.rrw ? fit.rrw->rrwDpsPerSqrtS : kNone,
                      fit.arw ? regionText(fit.arw->region) : std::string("-"),
                      fit.rrw ? regionText(fit.rrw->region) : std::string("-"),
                      bias ? bias->tauAtMinimumS : kNone});
        if (!fit.rrw) {
            missingRrw.push_back(channel.label + ": " + fit.rrwMissingReason);
        }
    }
    table.addComment("ARW: -1/2 line read at tau = 1 s; RRW: +1/2 line read at tau = 3 s (at "
                     "least 3 points), its 1-sigma from the points' equivalent degrees of "
                     "freedom (random-walk FM, errors taken as fully correlated); bias "
                     "instability: min ADEV / 0.664 (IEEE Std 952)");
    if (anyUpperBound) {
        table.addComment("bias instability 'upper bound': no flat region around the minimum "
                         "(the ARW and RRW lines cross there), so the flicker floor lies below");
    }
    for (const std::string& line : missingRrw) {
        table.addComment(line);
    }
    table.addComment("'-': the curve has no such region (e.g. no +1/2 slope when the record is "
                     "short next to the ARW/RRW crossover tau = sqrt(3) N / K, or no interior "
                     "minimum); --arw-region/--rrw-region fix the regions by hand");
    return table;
}

Table correlationTable(const Recording& recording) {
    const std::vector<std::string> names =
        recording.channelNames.empty() ? Recording::defaultChannelNames(recording.gyroCount())
                                       : recording.channelNames;
    std::vector<Table::Column> columns = {{"channel"}};
    for (const std::string& name : names) {
        columns.push_back({name, 4});
    }
    Table table("ARW correlation (first differences of the rates)", columns);
    const Eigen::MatrixXd correlation = arwCorrelation(recording);
    for (Eigen::Index i = 0; i < correlation.rows(); ++i) {
        std::vector<Table::Cell> row = {names[static_cast<std::size_t>(i)]};
        for (Eigen::Index j = 0; j < correlation.cols(); ++j) {
            row.emplace_back(correlation(i, j));
        }
        table.addRow(std::move(row));
    }
    return table;
}

std::string columnStem(std::string label) {
    std::replace(label.begin(), label.end(), ' ', '_');
    return label;
}

void writeCurves(const std::string& path, const std::vector<ChannelAllanCurve>& curves,
                 const std::string& source, const std::vector<std::string>& notes) {
    const auto asVector = [](const std::vector<double>& values) {
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
            values.data(), static_cast<Eigen::Index>(values.size())));
    };
    std::vector<Eigen::VectorXd> series = {asVector(curves.front().curve.tauS)};
    std::vector<std::string> names = {"tau_s"};
    for (const ChannelAllanCurve& channel : curves) {
        const std::string stem = columnStem(channel.label);
        series.push_back(asVector(channel.curve.adevDps));
        names.push_back(stem + "_adev_dps");
        series.push_back(asVector(channel.curve.lowerDps));
        names.push_back(stem + "_lower_dps");
        series.push_back(asVector(channel.curve.upperDps));
        names.push_back(stem + "_upper_dps");
    }
    std::vector<CsvColumn> columns;
    for (std::size_t i = 0; i < series.size(); ++i) {
        columns.emplace_back(names[i], series[i]);
    }
    std::vector<std::string> header = {
        "vgyro overlapping Allan deviation of " + source,
        "bounds: 1-sigma (68.3 %) chi-square, white-FM EDF (NIST SP 1065)"};
    header.insert(header.end(), notes.begin(), notes.end());
    writeColumnsCsv(path, header, columns);
}

void writeTable(const Table& table, const Arguments& args, std::ostream& out) {
    if (args.has("csv")) {
        table.writeCsv(out);
    } else {
        table.writeAligned(out);
    }
}

std::string sourceText(const std::string& path, int channels, Eigen::Index samples, double fsHz) {
    std::ostringstream text;
    text << "source: " << path << " (" << channels << (channels == 1 ? " channel, " : " gyros, ")
         << samples << " samples at " << fsHz << " Hz)";
    return text.str();
}

// "Identify, then feed the filters": the array model from --arw/--rrw/--corr when given,
// else the one fitted on the gyros' curves; both models run over the recording and their
// outputs' curves join the gyros'. Returns what the reader should know about them.
std::vector<std::string> appendFused(std::vector<ChannelAllanCurve>& curves,
                                     const std::optional<Recording>& array, const Arguments& args) {
    if (!array) {
        throw std::invalid_argument("allan: --fused needs a recording of the whole array, not a "
                                    "single channel");
    }
    const auto q = args.value("q");
    if (!q) {
        throw std::invalid_argument("allan: --fused needs --q (q_omega of the direct model)");
    }
    const double qOmega = parseNumber(*q, "--q");
    const bool given = args.has("arw") || args.has("rrw");
    const GyroArrayModel model =
        given ? arrayModel(args, array->gyroCount(), array->fsHz, {})
              : identifiedArrayModel(*array, curves, fitOptions(args, array->sampleCount()));
    appendFusedAllanCurves(curves, *array, model, qOmega, filterOptions(args), curveOptions(args));
    std::ostringstream note;
    note << "fused outputs: direct at q_omega = " << qOmega << " deg/h and differencing, noise "
         << (given ? "from --arw/--rrw/--corr" : "as fitted here (ARW, RRW, ARW correlation)")
         << ":";
    for (int g = 0; g < model.gyroCount(); ++g) {
        note << " gyro " << g + 1 << " ARW "
             << units::arwToDegPerSqrtHour(model.gyro(g).arwDpsPerSqrtHz) << " deg/sqrt(h), RRW "
             << units::rrwToDegPerHourPerSqrtHour(model.gyro(g).rrwDpsPerSqrtS)
             << " deg/h/sqrt(h);";
    }
    return {note.str()};
}

} // namespace

int allanCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = allanOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp("vgyro-cli allan FILE [options]",
                          "Overlapping Allan deviation of each gyro and of their mean, the noise "
                          "terms read off it (ARW, RRW, bias instability) and the ARW correlation "
                          "between the gyros. A file with one rate per line (optionally under a "
                          "header name) is one channel; it needs --fs.",
                          specs);
        return 0;
    }
    if (args.positional().size() != 1) {
        throw std::invalid_argument("allan: give exactly one data file (see --help)");
    }
    const std::string path = args.positional().front();
    const AllanOptions options = curveOptions(args);
    std::vector<ChannelAllanCurve> curves;
    std::optional<Recording> array;
    long long sampleCountOfSingle = 0;
    std::string source;
    if (std::optional<SingleChannel> single = readSingleChannel(path)) {
        const auto fs = args.value("fs");
        if (!fs) {
            throw std::invalid_argument("allan: a single-column file needs --fs");
        }
        const double fsHz = parseNumber(*fs, "--fs");
        curves.push_back({single->name, overlappingAllanDeviation(single->rateDps, fsHz, options)});
        source = sourceText(path, 1, single->rateDps.size(), fsHz);
        sampleCountOfSingle = single->rateDps.size();
    } else {
        LoadedRecording loaded = loadRecording(path, args);
        printLoadMessages(path, loaded);
        array = std::move(loaded.recording);
        curves = recordingAllanCurves(*array, options);
        source = sourceText(path, array->gyroCount(), array->sampleCount(), array->fsHz);
    }

    std::vector<std::string> fusedNotes;
    if (args.has("fused")) {
        fusedNotes = appendFused(curves, array, args);
    }
    const long long sampleCount = array ? array->sampleCount() : sampleCountOfSingle;
    Table fits = fitTable("Noise identification (overlapping Allan deviation): " + path, curves,
                          fitOptions(args, sampleCount));
    fits.addComment(source);
    for (const std::string& note : fusedNotes) {
        fits.addComment(note);
    }
    writeTable(fits, args, out);
    if (array) {
        out << '\n';
        writeTable(correlationTable(*array), args, out);
    }
    if (const auto curvesPath = args.value("curves")) {
        writeCurves(*curvesPath, curves, path, fusedNotes);
        std::cerr << "vgyro-cli: wrote Allan deviation curves to " << *curvesPath << '\n';
    }
    return 0;
}

} // namespace vgyro::cli
