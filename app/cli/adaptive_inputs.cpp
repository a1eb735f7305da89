#include "app/cli/adaptive_inputs.hpp"

#include "core/io/text_format.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace vgyro::cli {

namespace {

const AdaptiveOptions kDefaults;

} // namespace

std::vector<OptionSpec> adaptiveOptionSpecs() {
    return {{"adaptive", "",
             "also run the adaptive direct model (q_omega follows the motion, "
             "docs/adaptive-model.md): an 'adaptive' row, and adaptive_dps, "
             "adaptive_q_omega_deg_h and adaptive_error_dps columns in the fused CSV"},
            {"adaptive-bank", "QMIN:QMAX",
             "its bank of q_omega [deg/h] (default " + shortestNumberText(kDefaults.minQOmegaDegH) +
                 ":" + shortestNumberText(kDefaults.maxQOmegaDegH) + ")"},
            {"adaptive-per-decade", "N",
             "bank models per decade of q_omega, log-spaced (default " +
                 std::to_string(kDefaults.modelsPerDecade) + ")"},
            {"adaptive-switch-rate", "RATE",
             "expected motion changes per second [1/s] (default " +
                 shortestNumberText(kDefaults.switchRatePerS) + ")"}};
}

std::optional<AdaptiveOptions> adaptiveOptions(const Arguments& args) {
    if (!args.has("adaptive")) {
        for (const char* name : {"adaptive-bank", "adaptive-per-decade", "adaptive-switch-rate"}) {
            if (args.has(name)) {
                throw std::invalid_argument(std::string("--") + name + ": only with --adaptive");
            }
        }
        return std::nullopt;
    }
    AdaptiveOptions options;
    if (const auto bank = args.value("adaptive-bank")) {
        const auto colon = bank->find(':');
        if (colon == std::string::npos) {
            throw std::invalid_argument("--adaptive-bank: expected QMIN:QMAX in deg/h, got '" +
                                        *bank + "'");
        }
        options.minQOmegaDegH = parseNumber(bank->substr(0, colon), "--adaptive-bank QMIN");
        options.maxQOmegaDegH = parseNumber(bank->substr(colon + 1), "--adaptive-bank QMAX");
    }
    if (const auto perDecade = args.value("adaptive-per-decade")) {
        const long long n = parseInteger(*perDecade, "--adaptive-per-decade");
        if (n < 1 || n > std::numeric_limits<int>::max()) {
            throw std::invalid_argument(
                "--adaptive-per-decade: expected a whole number >= 1, got " + *perDecade);
        }
        options.modelsPerDecade = static_cast<int>(n);
    }
    if (const auto rate = args.value("adaptive-switch-rate")) {
        options.switchRatePerS = parseNumber(*rate, "--adaptive-switch-rate");
    }
    try {
        validate(options);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(std::string("--adaptive options: ") + error.what());
    }
    return options;
}

} // namespace vgyro::cli
