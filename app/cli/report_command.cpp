// fuse and sweep: the fusion models over a recording, tabulated like the paper's Tables 2-5.
#include "app/cli/adaptive_inputs.hpp"
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/pipeline/fusion_computation.hpp"
#include "core/pipeline/result_files.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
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
    return join({own, adaptiveOptionSpecs(), inputOptionSpecs(), arrayOptionSpecs(),
                 filterOptionSpecs(), referenceOptionSpecs()});
}

int reportCommand(const std::vector<std::string>& argv, std::ostream& out, bool fuse) {
    const auto specs = reportOptions(fuse);
    const Arguments args(argv, specs);
    const std::string name = fuse ? "fuse" : "sweep";
    if (args.has("help")) {
        out << formatHelp(
            "vgyro-cli " + name + " FILE [options]",
            fuse ? "Runs the direct model (for each q_omega), the differencing model and, with "
                   "--adaptive, the adaptive direct model over a recording, prints the statistics "
                   "table and optionally writes the fused rates."
                 : "Tabulates the direct model over a list of q_omega values against the "
                   "differencing model (and with --adaptive the adaptive model) and the "
                   "individual gyros (the paper's Tables 2-5).",
            specs);
        return 0;
    }
    if (args.positional().size() != 1) {
        throw std::invalid_argument(name + ": give exactly one data file (see --help)");
    }
    const std::string path = args.positional().front();
    const std::optional<std::string> output = outputPath(args, "output", {path});
    LoadedRecording loaded = loadRecording(path, args);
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
    const std::optional<AdaptiveOptions> adaptive = adaptiveOptions(args);

    // The same pipeline as the GUI's: one run per q_omega, the differencing and the adaptive
    // model once.
    auto shared = std::make_shared<const Recording>(std::move(loaded.recording));
    FusionRequest request{shared,
                          std::make_shared<const GyroArrayModel>(array),
                          options,
                          {referenceSignal(args, *shared)},
                          qOmegas.front(),
                          adaptive,
                          sampleSpan(args, *shared),
                          1};
    FusionComputation computation;
    std::vector<FusionResultPtr> results;
    for (const double q : qOmegas) {
        request.qOmega = q;
        results.push_back(computation.run(request, results.size() + 1, {}));
    }
    const std::string source = std::filesystem::path(path).filename().string();
    const Table table = statisticsTable(results, source);
    if (args.has("csv")) {
        table.writeCsv(out);
    } else if (args.has("markdown")) {
        table.writeMarkdown(out);
    } else {
        table.writeAligned(out);
    }
    if (output) {
        writeFusedCsv(*output, results, source);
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
