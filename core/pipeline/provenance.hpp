#pragma once
// What it takes to reproduce a fusion run's numbers, as comment lines for the files made from
// it (the statistics tables and the fused series, from the GUI and from vgyro-cli alike):
// the source, the array's noise, the filter options, q_omega, the adaptive model's options,
// the reference and the span.

#include "core/pipeline/fusion_result.hpp"

#include <string>
#include <vector>

namespace vgyro {

// Lines for runs of the request's recording, array, options and span with the reference
// resolved as given, over the q_omega values listed.
std::vector<std::string> runProvenance(const FusionRequest& request,
                                       const ReferenceSignal& resolvedReference,
                                       const std::vector<double>& qOmegas,
                                       const std::string& source);

// Lines for results of one recording, array, options, reference and span that differ in
// q_omega only (at least one). Throws std::invalid_argument for an empty list.
std::vector<std::string> resultProvenance(const std::vector<FusionResultPtr>& results,
                                          const std::string& source);

// The reference in words, with its parameters ("sine 62.83 deg/s at 0.25 Hz, ...").
std::string describeReference(const ReferenceSignal& reference);

} // namespace vgyro
