// vgyro-cli convert: a recording from CSV to MAT or back, chosen by the file extensions.
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/mat_file.hpp"

#include <iostream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

std::vector<OptionSpec> convertOptions() {
    return join({{{"out-var", "NAME", ".mat output: variable name (default vgyro)"},
                  {"mat-version", "5|7", ".mat output: v5, or v7 compressed (default 7)"},
                  {"help", "", "show this help"}},
                 inputOptionSpecs()});
}

MatWriteOptions matWriteOptions(const Arguments& args) {
    MatWriteOptions options;
    options.variable = args.value("out-var").value_or(options.variable);
    const std::string version = args.value("mat-version").value_or("7");
    if (version != "5" && version != "7") {
        throw std::invalid_argument("--mat-version: expected 5 or 7, got '" + version + "'");
    }
    options.version = version == "5" ? MatVersion::V5 : MatVersion::V7Compressed;
    return options;
}

} // namespace

int convertCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = convertOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp("vgyro-cli convert IN OUT [options]",
                          "Converts a recording between CSV and MATLAB .mat files (v4, v5, v7 and "
                          "v7.3 in, v5 or v7 out), chosen by the extensions. The .mat output "
                          "holds the matrix [time_s, gyros..., reference] with one sample per "
                          "row, its column names in <var>_columns and fs_hz.",
                          specs);
        return 0;
    }
    if (args.positional().size() != 2) {
        throw std::invalid_argument("convert: give an input and an output file (see --help)");
    }
    const std::string& input = args.positional()[0];
    const std::string& output = args.positional()[1];
    refuseOverwritingInput(output, "output", {input});
    const LoadedRecording loaded = loadRecording(input, args);
    printLoadMessages(input, loaded);
    const Recording& recording = loaded.recording;
    if (hasMatExtension(output)) {
        writeMatFile(output, recording, matWriteOptions(args));
    } else {
        writeRecordingCsv(output, recording, {});
    }
    out << "wrote " << output << ": " << recording.gyroCount() << " gyros, "
        << recording.sampleCount() << " samples at " << recording.fsHz << " Hz\n";
    return 0;
}

} // namespace vgyro::cli
