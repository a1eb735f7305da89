#include "core/filters/filter_options.hpp"

#include <cmath>
#include <stdexcept>

namespace vgyro {

void validate(const FilterOptions& options) {
    // 0 is the paper's start (x = 0 known exactly): every scalar update still divides by
    // the innovation variance, which holds the measurement noise r > 0.
    if (!(options.initialBiasVarianceDps2 >= 0.0) ||
        !std::isfinite(options.initialBiasVarianceDps2)) {
        throw std::invalid_argument("initial bias variance must be finite and >= 0 (deg/s)^2");
    }
    if (!(options.initialRateVarianceDps2 >= 0.0) ||
        !std::isfinite(options.initialRateVarianceDps2)) {
        throw std::invalid_argument("initial rate variance must be finite and >= 0 (deg/s)^2");
    }
}

} // namespace vgyro
