#pragma once
// The adaptive direct model: the direct model (MODEL.md, model 1) whose q_omega follows the
// motion online. An interacting multiple model (IMM, Blom and Bar-Shalom 1988) runs a bank of
// direct models with log-spaced q_omega; the regime may switch at any sample ("fixed share":
// stay with probability 1 - p, else restart uniformly over the bank), and the estimate is the
// bank's probability-weighted mix. Causal and deterministic; docs/adaptive-model.md says why
// this method and what each parameter does.
//
// Only the rate subsystem needs the bank. Write the biases as b = 1 beta + (relative part), with
// beta = g^T b the mean bias weighted by the inverse RRW PSDs (g = Q_b^-1 1 / 1^T Q_b^-1 1):
// then the increments of beta are independent of those of the relative biases W b, q_omega
// enters sigma = omega + beta alone, and beta is exactly the direct model's unobservable
// direction (its DC gain sigma_omega^2 / (sigma_omega^2 + s_b^2), 1/s_b^2 = sum 1/sigma_bi^2).
// The common-mode reading c^T y (c the BLUE weights of the noise) sees sigma + (c - g)^T b. The
// relative biases, the same for every bank model, are estimated once by a Kalman filter on the
// N-1 whitened differences (the differencing model), and each bank model is a 2-state filter on
// the reading c^T y - (c - g)^T b_hat. When c = g (equal RRW and R^-1 1 parallel to 1: identical
// gyros, every preset) the correction vanishes and each bank model is exactly the direct model at
// its q_omega. Otherwise the bank ignores what the common mode tells about the relative biases
// and treats the error of b_hat as part of the reading noise: see adaptiveBankIsExact.

#include "core/filters/common_mode_imm.hpp"
#include "core/filters/filter_options.hpp"
#include "core/filters/fusion_filter.hpp"
#include "core/model/gyro_array.hpp"

#include <Eigen/Core>
#include <memory>

namespace vgyro {

namespace detail {
class KalmanEngine;
}

struct AdaptiveOptions {
    // The bank: q_omega [deg/h] from min to max, log-spaced with modelsPerDecade per decade
    // (the end points included; min = max gives a single model, the plain direct model).
    double minQOmegaDegH = 10.0;
    double maxQOmegaDegH = 1e6;
    int modelsPerDecade = 2;
    // Expected motion changes per second: the per-sample probability of leaving the current
    // q_omega is p = 1 - exp(-switchRatePerS / fs).
    double switchRatePerS = 0.1;
    bool operator==(const AdaptiveOptions&) const = default;
};

// Throws std::invalid_argument unless min and max are finite, 0 < min <= max,
// modelsPerDecade >= 1 and switchRatePerS is finite and > 0.
void validate(const AdaptiveOptions& options);

// The bank's q_omega values [deg/h], ascending.
Eigen::VectorXd qOmegaBankDegH(const AdaptiveOptions& options);

// True when the 2-state bank is exactly a bank of direct models for this array: c = g to
// rounding (see above). When false the bank approximates them (docs/adaptive-model.md).
bool adaptiveBankIsExact(const GyroArrayModel& array);

class AdaptiveDirectFilter final : public FusionFilter {
public:
    // Throws std::invalid_argument when the options are invalid.
    explicit AdaptiveDirectFilter(const GyroArrayModel& array, const AdaptiveOptions& adaptive = {},
                                  const FilterOptions& options = {});
    ~AdaptiveDirectFilter() override;

    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps) override;
    // The same, and qOmegaDegH receives the effective q_omega [deg/h] after each sample: the
    // probability-weighted geometric mean of the bank (K entries), rounded to float32. It is a
    // diagnostic read on a log axis, where 7 significant digits are more than it means, and a
    // full-length series of it costs half as much (35 MB less for 12 h at 200 Hz).
    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps, Eigen::Ref<Eigen::VectorXf> qOmegaDegH);
    void reset() override;
    int gyroCount() const override { return gyroCount_; }
    // The mix never settles to one constant gain: no steady-state form.
    bool isSteady() const override { return false; }
    long long sampleCount() const override { return samples_; }
    long long steadySinceSample() const override { return -1; }

    const Eigen::VectorXd& bankQOmegaDegH() const { return bankQOmegaDegH_; }
    // Posterior probability of each bank model after the last sample (sums to 1).
    const Eigen::VectorXd& modelProbabilities() const { return bank_.probabilities(); }
    // Effective q_omega [deg/h] after the last sample (before any: the uniform prior's).
    double qOmegaDegH() const { return bank_.qOmegaDegH(); }

private:
    // Fills commonReadingDps_ with the block's bias-corrected common-mode readings; false when
    // the block is empty.
    bool prepareBlock(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps);

    int gyroCount_;
    Eigen::VectorXd bankQOmegaDegH_;
    InitialStateMode initialState_;
    Eigen::VectorXd commonWeights_; // c: the common-mode reading is c^T y
    // The relative biases' filter, whose output is c^T y - (c - g)^T b_hat; null when c = g.
    std::unique_ptr<detail::KalmanEngine> relativeBias_;
    detail::CommonModeImm bank_;
    Eigen::VectorXd commonReadingDps_; // per block, grown as needed
    long long samples_ = 0;
};

} // namespace vgyro
