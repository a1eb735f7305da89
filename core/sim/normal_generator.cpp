#include "core/sim/normal_generator.hpp"

#include <cmath>

namespace vgyro {

NormalGenerator::NormalGenerator(std::uint64_t seed)
    : engine_(seed) {}

double NormalGenerator::nextSymmetricUniform() {
    // (x >> 11) is uniform on the integers [0, 2^53); scaled by 2^-52 it lies in [0, 2)
    // and every value is exactly representable.
    constexpr double kTwoToMinus52 = 0x1.0p-52;
    return static_cast<double>(engine_() >> 11) * kTwoToMinus52 - 1.0;
}

double NormalGenerator::next() {
    if (hasCached_) {
        hasCached_ = false;
        return cached_;
    }
    double u1 = 0.0;
    double u2 = 0.0;
    double s = 0.0;
    do {
        u1 = nextSymmetricUniform();
        u2 = nextSymmetricUniform();
        s = u1 * u1 + u2 * u2;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    cached_ = u2 * factor;
    hasCached_ = true;
    return u1 * factor;
}

} // namespace vgyro
