#pragma once
// The direct model over a list of q_omega against the differencing model and the individual
// gyros, tabulated like the paper's Tables 2-5 (the GUI's q_omega sweep).

#include "core/io/table.hpp"
#include "core/pipeline/fusion_computation.hpp"

#include <functional>
#include <string>
#include <vector>

namespace vgyro {

// The request's recording, model and span with each q_omega; modelDone is called after each
// filter run (q_omegas.size() + 1 in all, + 1 more with the adaptive model). Throws
// FusionSuperseded when cancelled() says so (asked between blocks of samples),
// std::invalid_argument for a bad request.
Table sweepTable(const FusionRequest& request, const std::vector<double>& qOmegas,
                 const std::string& source, const FusionComputation::Superseded& cancelled,
                 const std::function<void()>& modelDone);

} // namespace vgyro
