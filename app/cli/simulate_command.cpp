#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/simulation_inputs.hpp"
#include "core/io/csv_writer.hpp"

#include <ostream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

std::vector<OptionSpec> simulateOptions() {
    return join({{{"output", "FILE", "CSV file to write (required)"}},
                 simulationOptionSpecs("duration [s] (default: the preset's, or 60)"),
                 {{"help", "", "show this help"}}});
}

} // namespace

int simulateCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = simulateOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp("vgyro-cli simulate [PRESET] -o FILE [options]",
                          "Simulates a gyro array (paper eq. 1) and writes it as CSV with the true "
                          "rate as reference column.\n" +
                              presetHelp() +
                              "Without a preset, --input, --arw and --rrw describe the run.",
                          specs);
        return 0;
    }
    const auto output = outputPath(args, "output", simulationInputFiles(args));
    if (!output) {
        throw std::invalid_argument("simulate: give the output file with -o FILE");
    }
    const SimulationSpec spec = simulationSpec(args, "simulate");
    const Recording recording = simulateArray(spec);
    std::vector<std::string> header = {"vgyro simulated array; rates in deg/s, time in s"};
    for (const std::string& line : arrayHeaderLines(spec.array)) {
        header.push_back(line);
    }
    writeRecordingCsv(*output, recording, header);
    out << "wrote " << *output << ": " << recording.gyroCount() << " gyros, "
        << recording.sampleCount() << " samples at " << recording.fsHz << " Hz ("
        << recording.durationS() << " s)\n";
    return 0;
}

} // namespace vgyro::cli
