// tune: the best q_omega for a recording, against its reference or by maximum likelihood.
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/analysis/q_omega_tuning.hpp"
#include "core/io/table.hpp"
#include "core/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <stdexcept>
#include <unistd.h>

namespace vgyro::cli {

namespace {

std::vector<OptionSpec> tuneOptions() {
    return join({{{"by", "reference|likelihood",
                   "reference: smallest error against the true rate; likelihood: the q_omega "
                   "that best explains the readings (no reference needed)"},
                  {"criterion", "sigma|rms",
                   "--by reference: the error's 1-sigma (default) or RMS [deg/s]"},
                  {"range", "QMIN:QMAX", "q_omega range [deg/h] (default 1:1e10)"},
                  {"points", "N", "log-spaced grid points over the range (default 41)"},
                  {"json", "", "print one JSON object instead of the table"},
                  {"help", "", "show this help"}},
                 inputOptionSpecs(),
                 arrayOptionSpecs(),
                 filterOptionSpecs(),
                 referenceOptionSpecs()});
}

TuningCriterion criterionOption(const Arguments& args) {
    const std::string by = args.value("by").value_or("");
    const auto criterion = args.value("criterion");
    if (by == "likelihood") {
        if (criterion) {
            throw std::invalid_argument("--criterion applies to --by reference only");
        }
        return TuningCriterion::LogLikelihood;
    }
    if (by != "reference") {
        throw std::invalid_argument("--by: expected reference or likelihood, got '" + by + "'");
    }
    const std::string name = criterion.value_or("sigma");
    if (name == "sigma" || name == "rms") {
        return name == "sigma" ? TuningCriterion::ErrorStd : TuningCriterion::ErrorRms;
    }
    throw std::invalid_argument("--criterion: expected sigma or rms, got '" + name + "'");
}

void readRange(const Arguments& args, QOmegaTuningSpec& spec) {
    if (const auto range = args.value("range")) {
        const auto colon = range->find(':');
        if (colon == std::string::npos) {
            throw std::invalid_argument("--range: expected QMIN:QMAX in deg/h, got '" + *range +
                                        "'");
        }
        spec.minQOmegaDegH = parseNumber(range->substr(0, colon), "--range QMIN");
        spec.maxQOmegaDegH = parseNumber(range->substr(colon + 1), "--range QMAX");
    }
    if (const auto points = args.value("points")) {
        spec.gridPoints = static_cast<int>(parseInteger(*points, "--points"));
    }
}

// %.17g: reads back as the same double. JSON has no infinity or NaN: null.
std::string jsonNumber(double value) {
    if (!std::isfinite(value)) {
        return "null";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string valueLabel(TuningCriterion criterion) {
    switch (criterion) {
    case TuningCriterion::ErrorStd:
        return "1-sigma error [deg/s]";
    case TuningCriterion::ErrorRms:
        return "RMS error [deg/s]";
    case TuningCriterion::LogLikelihood:
        break;
    }
    return "log-likelihood";
}

// Grid and refinement points, ascending in q_omega, each tagged with where it comes from.
struct CurvePoint {
    TuningPoint point;
    bool refined = false;
};
std::vector<CurvePoint> curve(const QOmegaTuning& tuning) {
    std::vector<CurvePoint> points;
    for (const TuningPoint& p : tuning.grid) {
        points.push_back({p, false});
    }
    for (const TuningPoint& p : tuning.refinement) {
        points.push_back({p, true});
    }
    std::stable_sort(points.begin(), points.end(), [](const CurvePoint& a, const CurvePoint& b) {
        return a.point.qOmegaDegH < b.point.qOmegaDegH;
    });
    return points;
}

void writeJson(std::ostream& out, const QOmegaTuning& tuning, const std::string& by,
               double spanStartS, double spanEndS) {
    out << "{\"best_q_omega_deg_h\": " << jsonNumber(tuning.best.qOmegaDegH)
        << ", \"best_value\": " << jsonNumber(tuning.best.value) << ", \"by\": \"" << by
        << "\", \"criterion\": \"" << criterionName(tuning.criterion) << "\", \"value_unit\": \""
        << (tuning.criterion == TuningCriterion::LogLikelihood ? "1" : "deg/s")
        << "\", \"span_s\": [" << jsonNumber(spanStartS) << ", " << jsonNumber(spanEndS)
        << "], \"best_at_range_end\": " << (tuning.bestAtRangeEnd ? "true" : "false")
        << ", \"differencing_value\": "
        << (tuning.differencingValue ? jsonNumber(*tuning.differencingValue) : "null")
        << ", \"curve\": [";
    const std::vector<CurvePoint> points = curve(tuning);
    for (std::size_t i = 0; i < points.size(); ++i) {
        out << (i == 0 ? "" : ", ")
            << "{\"q_omega_deg_h\": " << jsonNumber(points[i].point.qOmegaDegH)
            << ", \"value\": " << jsonNumber(points[i].point.value)
            << ", \"refined\": " << (points[i].refined ? "true" : "false") << '}';
    }
    out << "]}\n";
}

void writeTable(std::ostream& out, const QOmegaTuning& tuning, const std::string& path,
                double spanStartS, double spanEndS) {
    const bool likelihood = tuning.criterion == TuningCriterion::LogLikelihood;
    Table table(
        "q_omega tuning: " + path,
        {{"q_omega [deg/h]", 6}, {valueLabel(tuning.criterion), likelihood ? 12 : 6}, {"point"}});
    table.addComment("span: " + significantNumberText(spanStartS, 9) + " .. " +
                     significantNumberText(spanEndS, 9) + " s");
    table.addComment(likelihood
                         ? "by likelihood: ln p(readings in the span | earlier readings) of the "
                           "direct model; the largest is best"
                         : "by reference: the direct model's error against the true rate over "
                           "the span; the smallest is best");
    if (tuning.differencingValue) {
        table.addComment("differencing model (no q_omega): " +
                         significantNumberText(*tuning.differencingValue, 6) + " deg/s");
    }
    for (const CurvePoint& p : curve(tuning)) {
        table.addRow({p.point.qOmegaDegH, p.point.value,
                      std::string(p.refined ? "golden section" : "grid")});
    }
    table.writeAligned(out);
    out << "best q_omega: " << significantNumberText(tuning.best.qOmegaDegH, 6) << " deg/h, "
        << valueLabel(tuning.criterion) << ' '
        << significantNumberText(tuning.best.value, likelihood ? 12 : 6) << '\n';
    if (tuning.bestAtRangeEnd) {
        out << "note: the best is at an end of the q_omega range; the optimum may lie beyond "
               "it (--range)\n";
    }
}

} // namespace

int tuneCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = tuneOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp(
            "vgyro-cli tune FILE --by reference|likelihood [options]",
            "Finds the direct model's best q_omega for a recording: its error against the "
            "reference (1-sigma or RMS) or its log-likelihood over the span, on a log-spaced "
            "grid refined by golden-section search on log10 q_omega. Likelihood estimates the "
            "rate's random-walk strength given ARW/RRW, not a dynamic optimum (README).",
            specs);
        return 0;
    }
    if (args.positional().size() != 1) {
        throw std::invalid_argument("tune: give exactly one data file (see --help)");
    }
    if (!args.has("by")) {
        throw std::invalid_argument("tune: give --by reference or --by likelihood");
    }
    const std::string path = args.positional().front();
    const LoadedRecording loaded = loadRecording(path, args);
    const Recording& recording = loaded.recording;
    printLoadMessages(path, loaded);

    QOmegaTuningSpec spec(arrayModel(args, recording.gyroCount(), recording.fsHz, loaded.header),
                          filterOptions(args));
    spec.criterion = criterionOption(args);
    spec.span = sampleSpan(args, recording);
    readRange(args, spec);
    const ReferenceSignal reference = criterionNeedsReference(spec.criterion)
                                          ? referenceSignal(args, recording)
                                          : ReferenceSignal::none();
    TuningControl control;
    if (::isatty(STDERR_FILENO) == 1) {
        control.progress = [](int done, int total) {
            std::cerr << "\rtune: " << done << '/' << total << " filter runs"
                      << (done >= total ? "\n" : "") << std::flush;
        };
    }
    const QOmegaTuning tuning = tuneQOmega(recording, reference, spec, control);
    const double spanStartS = recording.timeS(tuning.span.first);
    const double spanEndS = recording.timeS(tuning.span.first + tuning.span.count - 1);
    if (args.has("json")) {
        writeJson(out, tuning, *args.value("by"), spanStartS, spanEndS);
    } else {
        writeTable(out, tuning, path, spanStartS, spanEndS);
    }
    return 0;
}

} // namespace vgyro::cli
