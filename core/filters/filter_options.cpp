#include "core/filters/filter_options.hpp"

#include <cmath>
#include <stdexcept>

namespace vgyro {

void validate(const FilterOptions& options) {
    if (!(options.initialBiasVarianceDps2 > 0.0) ||
        !std::isfinite(options.initialBiasVarianceDps2)) {
        throw std::invalid_argument("initial bias variance must be > 0 (deg/s)^2");
    }
    if (!(options.initialRateVarianceDps2 > 0.0) ||
        !std::isfinite(options.initialRateVarianceDps2)) {
        throw std::invalid_argument("initial rate variance must be > 0 (deg/s)^2");
    }
}

} // namespace vgyro
