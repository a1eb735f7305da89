#pragma once
// The adaptive direct model: the direct model (MODEL.md, model 1) whose q_omega follows the
// motion online. An interacting multiple model (IMM, Blom and Bar-Shalom 1988) runs a bank of
// direct models with log-spaced q_omega; the regime may switch at any sample ("fixed share":
// stay with probability 1 - p, else restart uniformly over the bank), and the estimate is the
// bank's probability-weighted mix. Causal and deterministic; docs/adaptive-model.md says why
// this method and what each parameter does.
//
// Only the common mode needs the bank. In the engine's coordinates (the N-1 whitened
// differences W b, the common mode s = c^T b + omega, the unobservable mean bias u = -c^T b)
// q_omega enters s alone, and the rate estimate is s + u. The differences are independent of
// (s, u) in measurement; in process noise they couple through W Q_b c, which is zero when
// Q_b c is parallel to 1 (equal RRW and R^-1 1 parallel to 1: identical gyros, every preset).
// Then each bank model is exactly the direct model at its q_omega and the differences, the same
// for every model, drop out of the rate and of the model probabilities: each model is a 2-state
// filter on the common-mode reading m = c^T y. Otherwise the coupling is neglected (see
// adaptiveBankIsExact).

#include "core/filters/filter_options.hpp"
#include "core/filters/fusion_filter.hpp"
#include "core/model/gyro_array.hpp"

#include <Eigen/Core>

namespace vgyro {

struct AdaptiveOptions {
    // The bank: q_omega [deg/h] from min to max, log-spaced with modelsPerDecade per decade
    // (the end points included; min = max gives a single model, the plain direct model).
    double minQOmegaDegH = 10.0;
    double maxQOmegaDegH = 1e6;
    int modelsPerDecade = 2;
    // Expected motion changes per second: the per-sample probability of leaving the current
    // q_omega is p = 1 - exp(-switchRatePerS / fs).
    double switchRatePerS = 0.1;
};

// Throws std::invalid_argument unless min and max are finite, 0 < min <= max,
// modelsPerDecade >= 1 and switchRatePerS is finite and > 0.
void validate(const AdaptiveOptions& options);

// The bank's q_omega values [deg/h], ascending.
Eigen::VectorXd qOmegaBankDegH(const AdaptiveOptions& options);

// True when the 2-state bank is exactly a bank of direct models for this array: W Q_b c = 0 to
// rounding (see above). When false, what the differences tell about the biases' drift is not
// used for the rate (a loss bounded by the RRW; docs/adaptive-model.md).
bool adaptiveBankIsExact(const GyroArrayModel& array);

class AdaptiveDirectFilter final : public FusionFilter {
public:
    // Throws std::invalid_argument when the options are invalid.
    explicit AdaptiveDirectFilter(const GyroArrayModel& array, const AdaptiveOptions& adaptive = {},
                                  const FilterOptions& options = {});

    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps) override;
    // The same, and qOmegaDegH receives the effective q_omega [deg/h] after each sample: the
    // probability-weighted geometric mean of the bank (K entries).
    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps, Eigen::Ref<Eigen::VectorXd> qOmegaDegH);
    void reset() override;
    int gyroCount() const override { return static_cast<int>(commonWeights_.size()); }
    // The mix never settles to one constant gain: no steady-state form.
    bool isSteady() const override { return false; }
    long long sampleCount() const override { return samples_; }
    long long steadySinceSample() const override { return -1; }

    const Eigen::VectorXd& bankQOmegaDegH() const { return bankQOmegaDegH_; }
    // Posterior probability of each bank model after the last sample (sums to 1).
    const Eigen::VectorXd& modelProbabilities() const { return probability_; }
    // Effective q_omega [deg/h] after the last sample (before any: the prior's).
    double qOmegaDegH() const;

private:
    double step(const Eigen::Ref<const Eigen::VectorXd>& ratesDps);

    // The model.
    Eigen::VectorXd commonWeights_;      // c, N: m = c^T y
    double commonVarianceDps2_;          // r = var(m) per sample
    double biasCommonIncrementDps2_;     // c^T Q_b c T per sample
    Eigen::VectorXd bankQOmegaDegH_;     // M
    Eigen::ArrayXd logQOmega_;           // ln q_omega of each model
    Eigen::ArrayXd commonIncrementDps2_; // c^T Q_b c T + sigma_omega^2 T per model
    double switchProbability_;           // p
    InitialStateMode initialState_;
    double initialCommonVarianceDps2_;  // P0 of s
    double initialCrossCovarianceDps2_; // P0 of (s, u)

    // Per model (structure of arrays): state (s, u) and the two covariance entries that
    // matter; P_uu grows without bound and never feeds back into anything, so it is not kept.
    Eigen::ArrayXd commonDps_;
    Eigen::ArrayXd meanBiasDps_;
    Eigen::ArrayXd commonVarianceEstDps2_;
    Eigen::ArrayXd crossCovarianceDps2_;
    Eigen::VectorXd probability_;
    long long samples_ = 0;

    // Per-sample scratch, sized once.
    Eigen::ArrayXd commonSpreadDps_; // s_j - mix mean
    Eigen::ArrayXd biasSpreadDps_;   // u_j - mix mean
    Eigen::ArrayXd prior_;           // predicted model probability
    Eigen::ArrayXd stay_;            // share of model j's own past in its mixed start
    Eigen::ArrayXd innovationDps_;
    Eigen::ArrayXd innovationVarianceDps2_;
};

} // namespace vgyro
