#include "app/cli/simulation_inputs.hpp"

#include "app/cli/cli_inputs.hpp"
#include "core/sim/scenarios.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace vgyro::cli {

namespace {

// A user's rate profile: "time_s,rate_dps" (or blank-separated) per line; '#' comments
// and one header line are allowed.
RateProfile readProfile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw std::invalid_argument(path + ": cannot open the rate profile");
    }
    std::vector<double> timesS;
    std::vector<double> ratesDps;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        std::string time;
        std::string rate;
        std::string extra;
        fields >> time >> rate >> extra;
        const std::string where = path + ":" + std::to_string(number);
        const auto first = static_cast<unsigned char>(time.empty() ? '0' : time[0]);
        if (timesS.empty() && !std::isdigit(first) &&
            std::string("+-.").find(time[0]) == std::string::npos) {
            continue; // the header
        }
        if (rate.empty() || !extra.empty()) {
            throw std::invalid_argument(where + ": expected two fields (time_s, rate_dps)");
        }
        timesS.push_back(parseNumber(time, where + ": time"));
        ratesDps.push_back(parseNumber(rate, where + ": rate"));
    }
    try {
        return RateProfile::table(std::move(timesS), std::move(ratesDps));
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(path + ": " + error.what());
    }
}

// The random walk's own seed, from the simulation's: deterministic, and not the stream of
// the gyros' noise.
std::uint64_t randomWalkSeed(std::uint64_t simulationSeed) {
    return simulationSeed ^ 0x9E3779B97F4A7C15ULL;
}

// fsHz and seed: the simulation's, for a random walk stepped once per sample.
RateProfile parseInput(const std::string& spec, double fsHz, std::uint64_t seed) {
    const auto colon = spec.find(':');
    const std::string kind = spec.substr(0, colon);
    if (kind == "profile") {
        if (colon == std::string::npos || colon + 1 == spec.size()) {
            throw std::invalid_argument("--input profile:FILE needs a file name");
        }
        return readProfile(spec.substr(colon + 1));
    }
    const std::vector<double> p = colon == std::string::npos
                                      ? std::vector<double>{}
                                      : parseNumberList(spec.substr(colon + 1), "--input " + kind);
    const auto need = [&](std::size_t count) {
        if (p.size() != count) {
            throw std::invalid_argument("--input " + kind + " takes " + std::to_string(count) +
                                        " numbers, got " + std::to_string(p.size()));
        }
    };
    if (kind == "constant") {
        need(1);
        return RateProfile::constant(p[0]);
    }
    if (kind == "sine") {
        need(2);
        return RateProfile::sine(p[0], p[1]);
    }
    if (kind == "swing-angle") {
        need(2);
        return RateProfile::swingFromAngle(p[0], p[1]);
    }
    if (kind == "swing-rate") {
        need(2);
        return RateProfile::swingFromRate(p[0], p[1]);
    }
    if (kind == "step") {
        need(3);
        return RateProfile::step(p[0], p[1], p[2]);
    }
    if (kind == "ramp") {
        need(3);
        return RateProfile::ramp(p[0], p[1], p[2]);
    }
    if (kind == "chirp") {
        need(4);
        return RateProfile::chirp(p[0], p[1], p[2], p[3]);
    }
    if (kind == "random-walk") {
        need(1);
        if (!(fsHz > 0.0) || !std::isfinite(fsHz)) {
            throw std::invalid_argument("--input random-walk: the sample rate must be > 0");
        }
        return RateProfile::randomWalk(p[0], 1.0 / fsHz, randomWalkSeed(seed));
    }
    throw std::invalid_argument("--input: unknown kind '" + kind + "'");
}

} // namespace

std::vector<OptionSpec> simulationOptionSpecs(const std::string& durationHelp) {
    return join(
        {{{"seed", "N", "random seed (default 1)"},
          {"duration", "S", durationHelp},
          {"fs", "HZ", "sample rate [Hz] (default: the preset's, or 200)"},
          {"gyros", "N", "number of gyros (custom; default 6)"},
          {"input", "SPEC",
           "true rate [deg/s]: constant:R | sine:A,F | swing-angle:DEG,F | swing-rate:A,F | "
           "step:R0,R1,T | ramp:R0,SLOPE,T0 | chirp:A,F0,F1,D | random-walk:Q (from 0, "
           "sigma_omega = Q/3600 (deg/s)/sqrt(s), one step per sample, seeded by --seed) | "
           "profile:FILE (time_s, rate_dps per line, linear in between)"}},
         arrayOptionSpecs()});
}

std::string presetHelp() {
    std::string presets = "Presets:\n";
    for (const std::string& name : scenarioNames()) {
        presets += "  " + name + ": " + scenario(name, 1).description + "\n";
    }
    return presets;
}

SimulationSpec simulationSpec(const Arguments& args, const std::string& command) {
    const auto seed =
        static_cast<std::uint64_t>(parseInteger(args.value("seed").value_or("1"), "--seed"));
    if (args.positional().size() > 1) {
        throw std::invalid_argument(command + ": at most one preset name");
    }

    std::optional<SimulationSpec> spec;
    if (!args.positional().empty()) {
        spec = scenario(args.positional().front(), seed).spec;
    }
    const double fsHz = args.value("fs") ? parseNumber(*args.value("fs"), "--fs")
                                         : (spec ? spec->array.fsHz() : 200.0);
    const int gyroCount = args.value("gyros")
                              ? static_cast<int>(parseInteger(*args.value("gyros"), "--gyros"))
                              : (spec ? spec->array.gyroCount() : 6);
    if (!spec || args.has("arw") || args.has("rrw") || args.has("corr") || args.has("fs") ||
        args.has("gyros")) {
        // Custom noise: options win; a preset supplies what they leave out.
        HeaderParameters fromPreset;
        if (spec) {
            for (const std::string& line : arrayHeaderLines(spec->array)) {
                const auto eq = line.find('=');
                fromPreset[line.substr(0, eq)] = line.substr(eq + 1);
            }
            if (gyroCount != spec->array.gyroCount()) {
                fromPreset.clear();
            }
        }
        const GyroArrayModel array = arrayModel(args, gyroCount, fsHz, fromPreset);
        const RateProfile input =
            args.value("input") ? parseInput(*args.value("input"), fsHz, seed)
            : spec              ? spec->input
                   : throw std::invalid_argument(command + ": give a preset or --input");
        Eigen::VectorXd bias =
            spec && gyroCount == spec->array.gyroCount() ? spec->initialBiasDps : Eigen::VectorXd();
        spec = SimulationSpec{array, input, spec ? spec->durationS : 60.0, seed, bias};
    } else if (args.value("input")) {
        spec->input = parseInput(*args.value("input"), fsHz, seed);
    }
    if (const auto duration = args.value("duration")) {
        spec->durationS = parseNumber(*duration, "--duration");
    }
    return *spec;
}

} // namespace vgyro::cli
