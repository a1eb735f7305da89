#pragma once
// The gyro-array simulator (the paper's Simulink model, eq. 1):
//   y_i(t_k) = omega(t_k) + b_i(k) + n_i(k),   b_i(k+1) = b_i(k) + sigma_bi sqrt(T) z,
// with n = L z, L the Cholesky factor of the per-sample ARW covariance (sigma_n^2 fs,
// correlated by the array's correlation matrix) and t_k = k / fs.

#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"
#include "core/sim/normal_generator.hpp"
#include "core/sim/rate_profile.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace vgyro {

struct SimulationSpec {
    GyroArrayModel array;
    RateProfile input;
    double durationS = 0.0; // K = round(durationS * fs) samples, K >= 2
    std::uint64_t seed = 0;
    Eigen::VectorXd initialBiasDps; // b_i(0), N entries; empty means all zero
};

// Generates consecutive blocks of one simulated run; blocks of any sizes concatenate to
// the same bits as one long block. Draw order per sample: N white-noise variates (gyro 1..N),
// then N bias-increment variates (gyro 1..N), always, so changing RRW leaves the white
// noise of a seed unchanged.
class ArraySimulator {
public:
    // Throws std::invalid_argument when initialBiasDps has neither 0 nor N entries or is not
    // finite.
    ArraySimulator(const GyroArrayModel& array, RateProfile input, std::uint64_t seed,
                   const Eigen::VectorXd& initialBiasDps);

    // The next sampleCount samples (sampleCount >= 1), reference = the true rate.
    Recording nextBlock(Eigen::Index sampleCount);
    Eigen::Index samplesGenerated() const { return nextSampleIndex_; }
    // The simulation parameters and seed, in data-sheet units.
    const std::string& description() const { return description_; }

private:
    RateProfile input_;
    double fsHz_;
    Eigen::MatrixXd whiteNoiseFactor_; // lower-triangular L, L L^T = per-sample covariance
    Eigen::VectorXd biasStepStdDps_;   // sigma_bi sqrt(T)
    Eigen::VectorXd biasDps_;
    NormalGenerator normal_;
    Eigen::Index nextSampleIndex_ = 0;
    std::string description_;
};

// The whole run of spec. Throws std::invalid_argument when durationS is not finite or gives
// fewer than 2 samples, or the initial bias is invalid.
Recording simulateArray(const SimulationSpec& spec);

} // namespace vgyro
