#include "core/filters/common_mode_imm.hpp"

#include "core/model/units.hpp"

#include <cmath>

namespace vgyro::detail {

CommonModeImm::CommonModeImm(const CommonModeModel& model, const Eigen::VectorXd& bankQOmegaDegH,
                             double switchProbability)
    : model_(model)
    , logQOmega_(bankQOmegaDegH.array().log())
    , switchProbability_(switchProbability) {
    const Eigen::ArrayXd sigmaOmega = bankQOmegaDegH.array() / units::kSecondsPerHour;
    commonIncrementDps2_ = sigmaOmega.square() * model.samplePeriodS + model.meanBiasIncrementDps2;
    const Eigen::Index models = bankQOmegaDegH.size();
    for (Eigen::ArrayXd* a : {&commonDps_, &meanBiasDps_, &commonVarianceDps2_,
                              &crossCovarianceDps2_, &commonSpreadDps_, &biasSpreadDps_, &prior_,
                              &stay_, &innovationDps_, &innovationVarianceDps2_}) {
        a->resize(models);
    }
    probability_.resize(models);
    reset(0.0);
}

void CommonModeImm::reset(double initialCommonDps) {
    commonDps_.setConstant(initialCommonDps);
    meanBiasDps_.setZero();
    commonVarianceDps2_.setConstant(model_.initialCommonVarianceDps2);
    crossCovarianceDps2_.setConstant(model_.initialCrossCovarianceDps2);
    probability_.setConstant(1.0 / static_cast<double>(probability_.size()));
}

double CommonModeImm::qOmegaDegH() const {
    return std::exp((probability_.array() * logQOmega_).sum());
}

double CommonModeImm::step(double commonReadingDps) {
    const auto mu = probability_.array();
    const double p = switchProbability_;
    const double restart = p / static_cast<double>(mu.size());

    // Mixing with pi_ij = (1 - p) delta_ij + p / M: model j starts from
    // x0_j = xbar + a_j d_j and P0_j = a_j P_j + (1 - a_j) G + a_j (1 - a_j) d_j d_j^T, with
    // a_j = (1 - p) mu_j / prior_j, xbar and G the whole mix's mean and covariance and
    // d_j = x_j - xbar. Every term is >= 0 (no cancellation) and the cost is O(M), not O(M^2).
    const double commonMeanDps = (mu * commonDps_).sum();
    const double biasMeanDps = (mu * meanBiasDps_).sum();
    commonSpreadDps_ = commonDps_ - commonMeanDps;
    biasSpreadDps_ = meanBiasDps_ - biasMeanDps;
    const double mixCommonVariance = (mu * (commonVarianceDps2_ + commonSpreadDps_.square())).sum();
    const double mixCrossCovariance =
        (mu * (crossCovarianceDps2_ + commonSpreadDps_ * biasSpreadDps_)).sum();
    prior_ = (1.0 - p) * mu + restart;
    stay_ = (1.0 - p) * mu / prior_;
    commonDps_ = commonMeanDps + stay_ * commonSpreadDps_;
    meanBiasDps_ = biasMeanDps + stay_ * biasSpreadDps_;
    commonVarianceDps2_ = stay_ * commonVarianceDps2_ + (1.0 - stay_) * mixCommonVariance +
                          stay_ * (1.0 - stay_) * commonSpreadDps_.square();
    crossCovarianceDps2_ = stay_ * crossCovarianceDps2_ + (1.0 - stay_) * mixCrossCovariance +
                           stay_ * (1.0 - stay_) * commonSpreadDps_ * biasSpreadDps_;

    // Predict: sigma = omega + beta takes both random walks, beta its own (so they covary).
    commonVarianceDps2_ += commonIncrementDps2_;
    crossCovarianceDps2_ += model_.meanBiasIncrementDps2;

    // Update on the reading sigma + v, var(v) = r. Posterior variances as P r / S: no
    // cancellation even when P is far larger than r.
    const double r = model_.readingVarianceDps2;
    innovationDps_ = commonReadingDps - commonDps_;
    innovationVarianceDps2_ = commonVarianceDps2_ + r;
    commonDps_ += commonVarianceDps2_ / innovationVarianceDps2_ * innovationDps_;
    meanBiasDps_ += crossCovarianceDps2_ / innovationVarianceDps2_ * innovationDps_;
    commonVarianceDps2_ *= r / innovationVarianceDps2_;
    crossCovarianceDps2_ *= r / innovationVarianceDps2_;

    // Model probabilities: prior times the Gaussian likelihood of the innovation. The exponents
    // are shifted by their smallest, so the likeliest model never underflows. stay_ is free
    // again and holds the squared normalised innovations.
    stay_ = innovationDps_.square() / innovationVarianceDps2_;
    const double smallest = stay_.minCoeff();
    prior_ *= (-0.5 * (stay_ - smallest)).exp() * innovationVarianceDps2_.rsqrt();
    probability_ = (prior_ / prior_.sum()).matrix();
    return (probability_.array() * (commonDps_ - meanBiasDps_)).sum();
}

} // namespace vgyro::detail
