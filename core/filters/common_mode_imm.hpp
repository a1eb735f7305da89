#pragma once
// The adaptive model's bank: an interacting multiple model (IMM, Blom and Bar-Shalom 1988) over
// direct models of the array's rate subsystem that differ only in q_omega. Each model has the
// two states sigma = omega + beta (what the bias-corrected common-mode reading sees) and beta,
// the unobservable mean bias; the rate is sigma - beta. Regimes switch by "fixed share": stay
// with probability 1 - p, else restart uniformly over the bank.

#include <Eigen/Core>

namespace vgyro::detail {

struct CommonModeModel {
    double readingVarianceDps2 = 0.0;   // r: per-sample variance of the common-mode reading
    double meanBiasIncrementDps2 = 0.0; // per-sample variance of the mean bias's random walk
    double samplePeriodS = 0.0;
    // P0 of sigma and of (sigma, beta); P0 of beta itself never matters (see below).
    double initialCommonVarianceDps2 = 0.0;
    double initialCrossCovarianceDps2 = 0.0;
};

class CommonModeImm {
public:
    // bankQOmegaDegH: M >= 1 values [deg/h]; switchProbability: p per sample, in (0, 1).
    CommonModeImm(const CommonModeModel& model, const Eigen::VectorXd& bankQOmegaDegH,
                  double switchProbability);

    // Back to the prior: every model at sigma = initialCommonDps, beta = 0, probabilities 1/M.
    void reset(double initialCommonDps);
    // One sample of the common-mode reading [deg/s] in; the rate estimate [deg/s] out.
    double step(double commonReadingDps);

    const Eigen::VectorXd& probabilities() const { return probability_; }
    // The probability-weighted geometric mean of the bank [deg/h].
    double qOmegaDegH() const;

private:
    CommonModeModel model_;
    Eigen::ArrayXd logQOmega_;
    Eigen::ArrayXd commonIncrementDps2_; // per model: sigma_omega^2 T + the mean bias's share
    double switchProbability_;

    // Per model (structure of arrays): the state and the two covariance entries that matter;
    // P of beta alone grows without bound and never feeds back into anything, so it is not kept.
    Eigen::ArrayXd commonDps_;
    Eigen::ArrayXd meanBiasDps_;
    Eigen::ArrayXd commonVarianceDps2_;
    Eigen::ArrayXd crossCovarianceDps2_;
    Eigen::VectorXd probability_;

    // Per-sample scratch, sized once.
    Eigen::ArrayXd commonSpreadDps_; // sigma_j - mix mean
    Eigen::ArrayXd biasSpreadDps_;   // beta_j - mix mean
    Eigen::ArrayXd prior_;           // predicted model probability
    Eigen::ArrayXd stay_;            // share of model j's own past in its mixed start
    Eigen::ArrayXd innovationDps_;
    Eigen::ArrayXd innovationVarianceDps2_;
};

} // namespace vgyro::detail
