// bode: frequency response of both models from a rate common to all gyros.
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "core/analysis/frequency_response.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/table.hpp"

#include <ostream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

std::vector<OptionSpec> bodeOptions() {
    return join({{{"q", "LIST", "q_omega values [paper unit, deg/h] (default 1e2,1e3,1e4,1e5,1e6)"},
                  {"gyros", "N", "number of gyros (default 6, or the file's)"},
                  {"fs", "HZ", "sample rate [Hz] (default 200, or the file's)"},
                  {"fmin", "HZ", "lowest frequency [Hz] (default 1e-4)"},
                  {"fmax", "HZ", "highest frequency [Hz] (default Nyquist)"},
                  {"points-per-decade", "N", "frequency points per decade (default 50)"},
                  {"from", "FILE", "take N, fs and the noise parameters from a recording's header"},
                  {"output", "FILE", "write the curves as CSV"},
                  {"csv", "", "print the table as CSV"},
                  {"help", "", "show this help"}},
                 arrayOptionSpecs(),
                 filterOptionSpecs()});
}

} // namespace

int bodeCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = bodeOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp("vgyro-cli bode [options]",
                          "Bode magnitude [dB] and phase [deg] of the direct model (continuous "
                          "steady state and the discrete filter) and of the differencing model, "
                          "with DC gain and -3 dB bandwidth per q_omega.",
                          specs);
        return 0;
    }
    int gyroCount = 6;
    double fsHz = 200.0;
    HeaderParameters header;
    if (const auto from = args.value("from")) {
        const Arguments none({}, {});
        LoadedRecording loaded = loadRecording(*from, none);
        gyroCount = loaded.recording.gyroCount();
        fsHz = loaded.recording.fsHz;
        header = std::move(loaded.header);
    }
    if (const auto g = args.value("gyros")) {
        gyroCount = static_cast<int>(parseInteger(*g, "--gyros"));
    }
    if (const auto fs = args.value("fs")) {
        fsHz = parseNumber(*fs, "--fs");
    }
    if (gyroCount < 2) {
        throw std::invalid_argument("--gyros: a gyro array needs at least 2 gyros");
    }
    const GyroArrayModel array = arrayModel(args, gyroCount, fsHz, header);
    const FilterOptions options = filterOptions(args);
    const std::vector<double> qOmegas =
        parseNumberList(args.value("q").value_or("1e2,1e3,1e4,1e5,1e6"), "--q");
    const double fmin = parseNumber(args.value("fmin").value_or("1e-4"), "--fmin");
    const double fmax =
        args.value("fmax") ? parseNumber(*args.value("fmax"), "--fmax") : 0.5 * fsHz;
    const int perDecade = static_cast<int>(
        parseInteger(args.value("points-per-decade").value_or("50"), "--points-per-decade"));
    const std::vector<double> frequencies = logSpacedFrequencies(fmin, fmax, perDecade);

    Table table("Frequency response, common rate -> fused estimate", {{"model"},
                                                                      {"q_omega [deg/h]", 3},
                                                                      {"DC gain theory", 6},
                                                                      {"DC gain discrete", 6},
                                                                      {"BW continuous [Hz]", 5},
                                                                      {"BW discrete [Hz]", 5}});
    table.addComment("array: " + std::to_string(gyroCount) + " gyros at " + std::to_string(fsHz) +
                     " Hz");
    for (const std::string& line : arrayHeaderLines(array)) {
        table.addComment("array: " + line);
    }
    std::vector<Eigen::VectorXd> curves;
    std::vector<std::string> names;
    const auto addCurves = [&](const std::string& label, const TransferFunction& h) {
        const BodeCurve c = bode(h, frequencies);
        curves.push_back(Eigen::Map<const Eigen::VectorXd>(
            c.magnitudeDb.data(), static_cast<Eigen::Index>(c.magnitudeDb.size())));
        names.push_back(label + "_magnitude_db");
        curves.push_back(Eigen::Map<const Eigen::VectorXd>(
            c.phaseDeg.data(), static_cast<Eigen::Index>(c.phaseDeg.size())));
        names.push_back(label + "_phase_deg");
    };
    // A missing bandwidth: |H| above half power up to Nyquist (or two decades above the
    // continuous filter's fastest pole), or no such figure for the model.
    const auto bandwidth = [](const TransferFunction& h) -> Table::Cell {
        const std::optional<double> hz = bandwidthHz(h);
        return hz ? Table::Cell(*hz) : Table::Cell(Table::NoValue{"> Nyquist"});
    };
    for (const double q : qOmegas) {
        const ContinuousDirectResponse continuous(array, q);
        const DiscreteResponse discrete = discreteDirectResponse(array, q, options);
        table.addRow({std::string("direct"), q, directDcGainTheory(array, q),
                      std::abs(discrete.at(0.0)), bandwidth(continuous), bandwidth(discrete)});
        std::ostringstream label;
        label << "direct_q" << q;
        addCurves(label.str() + "_continuous", continuous);
        addCurves(label.str() + "_discrete", discrete);
    }
    const DiscreteResponse differencing = discreteDifferencingResponse(array, options);
    table.addRow({std::string("differencing"), Table::NoValue{"n/a"}, 1.0,
                  std::abs(differencing.at(0.0)), Table::NoValue{"n/a"}, bandwidth(differencing)});
    addCurves("differencing_discrete", differencing);
    table.addComment("note: bandwidth = half-power point |H| = |H(0)|/sqrt(2) (-3.0103 dB); "
                     "'> Nyquist' = |H| stays above it up to Nyquist (differencing passes a "
                     "common rate unchanged), 'n/a' = the model has no such figure (no "
                     "continuous form, no q_omega); both are empty in CSV");

    if (args.has("csv")) {
        table.writeCsv(out);
    } else {
        table.writeAligned(out);
    }
    if (const auto output = args.value("output")) {
        const Eigen::Map<const Eigen::VectorXd> f(frequencies.data(),
                                                  static_cast<Eigen::Index>(frequencies.size()));
        const Eigen::VectorXd fVec = f;
        std::vector<CsvColumn> columns = {CsvColumn("frequency_hz", fVec)};
        for (std::size_t i = 0; i < curves.size(); ++i) {
            columns.emplace_back(names[i], curves[i]);
        }
        writeColumnsCsv(*output, {"vgyro bode curves; magnitude in dB, phase in deg"}, columns);
    }
    return 0;
}

} // namespace vgyro::cli
