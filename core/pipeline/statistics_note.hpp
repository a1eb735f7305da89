#pragma once
// A line for the statistics notes that holds only for the results of the data, reference and
// span it was made for: the best q_omega of a tuning run. The GUI's statistics table and its
// exports carry it while those match, and drop it as soon as they do not.

#include "core/analysis/q_omega_tuning.hpp"
#include "core/pipeline/fusion_result.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace vgyro {

struct StatisticsNote {
    std::uint64_t dataRevision = 0; // FusionRequest::dataRevision: recording, array, options
    ReferenceSignal reference = ReferenceSignal::none(); // resolved (a fitted sine's figures)
    std::optional<SampleSpan> span;                      // nullopt: the whole recording
    std::string text;                                    // without the "note: " prefix

    bool appliesTo(const FusionResult& result) const;
};

// The note for a tuning of `result`'s data, reference and span:
// "best q_omega by 1-sigma error: 3.162e+04 deg/h (0.5612 deg/s)", "... by RMS error ...",
// or "best q_omega by likelihood: 1e+03 deg/h (log-likelihood 1.234e+06)"; a best point at
// the end of the range says that the optimum may lie beyond it.
StatisticsNote bestQOmegaNote(const FusionResult& result, const QOmegaTuning& tuning);

// "1-sigma error", "RMS error", "likelihood": the criterion in words.
std::string criterionTitle(TuningCriterion criterion);

} // namespace vgyro
