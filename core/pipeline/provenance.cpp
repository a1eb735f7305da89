#include "core/pipeline/provenance.hpp"

#include "core/io/noise_header.hpp"
#include "core/io/text_format.hpp"

#include <numbers>
#include <stdexcept>

namespace vgyro {

std::string describeReference(const ReferenceSignal& reference) {
    const auto number = shortestNumberText;
    return std::visit(
        [&](const auto& kind) -> std::string {
            using Kind = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<Kind, ReferenceSignal::None>) {
                return "none";
            } else if constexpr (std::is_same_v<Kind, ReferenceSignal::Constant>) {
                return "constant " + number(kind.valueDps) + " deg/s";
            } else if constexpr (std::is_same_v<Kind, ReferenceSignal::Sine>) {
                return "sine " + number(kind.amplitudeDps) + " deg/s at " +
                       number(kind.frequencyHz) + " Hz, phase " +
                       number(kind.phaseRad * 180.0 / std::numbers::pi) + " deg, offset " +
                       number(kind.offsetDps) + " deg/s";
            } else {
                return "the recording's reference column";
            }
        },
        reference.kind);
}

std::vector<std::string> runProvenance(const FusionRequest& request,
                                       const ReferenceSignal& resolvedReference,
                                       const std::vector<double>& qOmegas,
                                       const std::string& source) {
    const Recording& recording = *request.recording;
    std::vector<std::string> lines = {"source: " + source + " (" +
                                          std::to_string(recording.gyroCount()) + " gyros, " +
                                          std::to_string(recording.sampleCount()) + " samples at " +
                                          shortestNumberText(recording.fsHz) + " Hz)",
                                      "provenance: " + recording.provenance};
    for (const std::string& line : noiseHeaderLines(*request.array)) {
        lines.push_back(line);
    }
    const FilterOptions& options = request.options;
    lines.push_back(std::string("initial_state=") +
                    (options.initialState == InitialStateMode::Zero ? "zero" : "first") +
                    " p0_bias_dps2=" + shortestNumberText(options.initialBiasVarianceDps2) +
                    " p0_rate_dps2=" + shortestNumberText(options.initialRateVarianceDps2));
    std::string qList;
    for (const double q : qOmegas) {
        qList += (qList.empty() ? "" : ",") + shortestNumberText(q);
    }
    lines.push_back("q_omega_deg_per_h=" + qList);
    if (const auto& adaptive = request.adaptive) {
        lines.push_back("adaptive: q_omega bank " + shortestNumberText(adaptive->minQOmegaDegH) +
                        " .. " + shortestNumberText(adaptive->maxQOmegaDegH) + " deg/h, " +
                        std::to_string(adaptive->modelsPerDecade) + " models per decade, " +
                        "switch rate " + shortestNumberText(adaptive->switchRatePerS) + " /s");
    }
    lines.push_back("reference: " + describeReference(resolvedReference));
    if (request.statisticsSpan) {
        const SampleSpan& span = *request.statisticsSpan;
        lines.push_back("statistics over t = " + shortestNumberText(recording.timeS(span.first)) +
                        " .. " + shortestNumberText(recording.timeS(span.first + span.count - 1)) +
                        " s (" + std::to_string(span.count) + " samples)");
    } else {
        lines.push_back("statistics over the whole recording");
    }
    return lines;
}

std::vector<std::string> resultProvenance(const std::vector<FusionResultPtr>& results,
                                          const std::string& source) {
    if (results.empty()) {
        throw std::invalid_argument("provenance of no fusion result");
    }
    std::vector<double> qOmegas;
    for (const FusionResultPtr& result : results) {
        qOmegas.push_back(result->request.qOmega);
    }
    const FusionResult& first = *results.front();
    return runProvenance(first.request, first.resolvedReference, qOmegas, source);
}

} // namespace vgyro
