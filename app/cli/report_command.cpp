// fuse and sweep: both models over a recording, tabulated like the paper's Tables 2-5.
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/io/csv_writer.hpp"

#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

const char* const kDefaultQList = "1e2,1e3,1e4,1e6,1e8";

std::vector<OptionSpec> reportOptions(bool fuse) {
    std::vector<OptionSpec> own = {
        {"q", "LIST",
         std::string("q_omega values [paper unit, deg/h], comma-separated (default ") +
             kDefaultQList + ")"},
        {"csv", "", "print the table as CSV instead of aligned text"},
        {"markdown", "", "print the table as Markdown"},
        {"help", "", "show this help"}};
    if (fuse) {
        own.insert(own.begin(), {"output", "FILE", "write the fused time series as CSV"});
    }
    return join(
        {own, inputOptionSpecs(), arrayOptionSpecs(), filterOptionSpecs(), referenceOptionSpecs()});
}

std::string qLabel(double q) {
    std::ostringstream label;
    label << q;
    return label.str();
}

void writeFusedSeries(const std::string& path, const Recording& recording,
                      const GyroArrayModel& array, const FilterOptions& options,
                      const std::vector<double>& qOmegas, const std::vector<std::string>& header) {
    std::vector<Eigen::VectorXd> series;
    std::vector<std::string> names;
    for (const double q : qOmegas) {
        DirectFilter direct(array, q, options);
        series.push_back(runFilter(direct, recording));
        names.push_back("direct_q" + qLabel(q) + "_dps");
    }
    DifferencingFilter differencing(array, options);
    series.push_back(runFilter(differencing, recording));
    names.push_back("differencing_dps");
    series.push_back(recording.ratesDps.colwise().mean().transpose());
    names.push_back("mean_of_gyros_dps");

    std::vector<CsvColumn> columns = {CsvColumn("time_s", recording.timeS)};
    for (std::size_t i = 0; i < series.size(); ++i) {
        columns.emplace_back(names[i], series[i]);
    }
    if (recording.referenceDps) {
        columns.emplace_back("reference_dps", *recording.referenceDps);
    }
    writeColumnsCsv(path, header, columns);
}

int reportCommand(const std::vector<std::string>& argv, std::ostream& out, bool fuse) {
    const auto specs = reportOptions(fuse);
    const Arguments args(argv, specs);
    const std::string name = fuse ? "fuse" : "sweep";
    if (args.has("help")) {
        out << formatHelp(
            "vgyro-cli " + name + " FILE [options]",
            fuse ? "Runs the direct model (for each q_omega) and the differencing model over a "
                   "recording, prints the statistics table and optionally writes the fused rates."
                 : "Tabulates the direct model over a list of q_omega values against the "
                   "differencing model and the individual gyros (the paper's Tables 2-5).",
            specs);
        return 0;
    }
    if (args.positional().size() != 1) {
        throw std::invalid_argument(name + ": give exactly one data file (see --help)");
    }
    const std::string path = args.positional().front();
    const std::optional<std::string> output = outputPath(args, "output", {path});
    const LoadedRecording loaded = loadRecording(path, args);
    const Recording& recording = loaded.recording;
    printLoadMessages(path, loaded);
    const GyroArrayModel array =
        arrayModel(args, recording.gyroCount(), recording.fsHz, loaded.header);
    const FilterOptions options = filterOptions(args);
    const std::vector<double> qOmegas =
        parseNumberList(args.value("q").value_or(kDefaultQList), "--q");
    for (const double q : qOmegas) {
        validateQOmega(q);
    }

    FusionReportSpec spec{array, options, referenceSignal(args, recording), qOmegas,
                          sampleSpan(args, recording)};
    const FusionReport report = fusionReport(recording, spec);
    std::ostringstream source;
    source << "source: " << path << " (" << recording.gyroCount() << " gyros, "
           << recording.sampleCount() << " samples at " << recording.fsHz << " Hz)";
    std::vector<std::string> provenance = {source.str()};
    for (const std::string& line : arrayHeaderLines(array)) {
        provenance.push_back("array: " + line);
    }
    provenance.push_back(
        std::string("filter: initial state ") +
        (options.initialState == InitialStateMode::Zero ? "zero" : "first sample") + ", P0 bias " +
        qLabel(options.initialBiasVarianceDps2) + " (deg/s)^2, P0 rate " +
        qLabel(options.initialRateVarianceDps2) + " (deg/s)^2");
    const Table table = fusionTable(report, "Virtual gyroscope: " + path, provenance);
    if (args.has("csv")) {
        table.writeCsv(out);
    } else if (args.has("markdown")) {
        table.writeMarkdown(out);
    } else {
        table.writeAligned(out);
    }
    if (output) {
        writeFusedSeries(*output, recording, array, options, qOmegas, provenance);
        std::cerr << "vgyro-cli: wrote fused rates to " << *output << '\n';
    }
    return 0;
}

} // namespace

int fuseCommand(const std::vector<std::string>& args, std::ostream& out) {
    return reportCommand(args, out, true);
}

int sweepCommand(const std::vector<std::string>& args, std::ostream& out) {
    return reportCommand(args, out, false);
}

} // namespace vgyro::cli
