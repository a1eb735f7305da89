#pragma once
// Standard normal variates that are the same bits on every platform and standard library.

#include <cstdint>
#include <random>

namespace vgyro {

// std::mt19937_64 is fully specified by the C++ standard, but the standard distributions
// are not (libstdc++, libc++ and MSVC give different numbers), so the mapping to a normal
// variate is done here:
//   - one 64-bit engine draw -> a uniform in [-1, 1) from its top 53 bits (exact);
//   - Marsaglia polar method: draw u1, then u2; reject the pair when s = u1^2 + u2^2 is
//     0 or >= 1; otherwise return u1 * f and cache u2 * f, f = sqrt(-2 ln(s) / s).
// So next() returns, in order, the first and second variate of each accepted pair.
// sqrt is exact in IEEE 754; log is the only libm function involved.
class NormalGenerator {
public:
    explicit NormalGenerator(std::uint64_t seed);

    double next();

private:
    double nextSymmetricUniform();

    std::mt19937_64 engine_;
    double cached_ = 0.0;
    bool hasCached_ = false;
};

} // namespace vgyro
