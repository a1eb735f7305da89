#include "core/filters/adaptive_direct_filter.hpp"

#include "core/filters/measurement_split.hpp"
#include "core/model/units.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace vgyro {

namespace {

const char* const kModelName = "adaptive";

} // namespace

void validate(const AdaptiveOptions& options) {
    const double low = options.minQOmegaDegH;
    const double high = options.maxQOmegaDegH;
    if (!(low > 0.0) || !std::isfinite(low) || !std::isfinite(high) || !(high >= low)) {
        throw std::invalid_argument("adaptive model: the q_omega bank needs 0 < min <= max, "
                                    "finite (paper unit deg/h)");
    }
    if (options.modelsPerDecade < 1) {
        throw std::invalid_argument("adaptive model: models per decade must be >= 1");
    }
    if (!(options.switchRatePerS > 0.0) || !std::isfinite(options.switchRatePerS)) {
        throw std::invalid_argument("adaptive model: switch rate must be finite and > 0 (1/s)");
    }
}

Eigen::VectorXd qOmegaBankDegH(const AdaptiveOptions& options) {
    validate(options);
    const double decades = std::log10(options.maxQOmegaDegH / options.minQOmegaDegH);
    // The end points are kept exactly; the spacing is the nearest to 1/modelsPerDecade decade.
    const Eigen::Index count = std::lround(decades * options.modelsPerDecade) + 1;
    std::vector<double> bank(static_cast<std::size_t>(count));
    for (std::size_t j = 0; j < bank.size(); ++j) {
        const double fraction =
            count > 1 ? static_cast<double>(j) / static_cast<double>(count - 1) : 0.0;
        bank[j] = j + 1 == bank.size() ? options.maxQOmegaDegH
                                       : options.minQOmegaDegH * std::pow(10.0, decades * fraction);
    }
    return Eigen::Map<const Eigen::VectorXd>(bank.data(), count);
}

bool adaptiveBankIsExact(const GyroArrayModel& array) {
    const MeasurementSplit split(array.measurementCovariancePerSample());
    const Eigen::VectorXd biasPsd = array.biasPsd();
    const Eigen::VectorXd coupling =
        split.differenceWeights() * biasPsd.cwiseProduct(split.commonWeights());
    const double scale = split.differenceWeights().cwiseAbs().maxCoeff() * biasPsd.maxCoeff() *
                         split.commonWeights().cwiseAbs().maxCoeff();
    return coupling.cwiseAbs().maxCoeff() <= 1e-12 * scale;
}

AdaptiveDirectFilter::AdaptiveDirectFilter(const GyroArrayModel& array,
                                           const AdaptiveOptions& adaptive,
                                           const FilterOptions& options)
    : bankQOmegaDegH_(qOmegaBankDegH(adaptive))
    , initialState_(options.initialState) {
    validate(options);
    const MeasurementSplit split(array.measurementCovariancePerSample());
    commonWeights_ = split.commonWeights();
    commonVarianceDps2_ = split.commonVarianceDps2();
    const double samplePeriodS = array.samplePeriodS();
    const Eigen::VectorXd& c = commonWeights_;
    biasCommonIncrementDps2_ = c.dot(array.biasPsd().cwiseProduct(c)) * samplePeriodS;

    const Eigen::ArrayXd sigmaOmega = bankQOmegaDegH_.array() / units::kSecondsPerHour;
    commonIncrementDps2_ = biasCommonIncrementDps2_ + sigmaOmega.square() * samplePeriodS;
    logQOmega_ = bankQOmegaDegH_.array().log();
    switchProbability_ = -std::expm1(-adaptive.switchRatePerS * samplePeriodS);

    // P0 = X diag(P0_b, P0_omega) X^T in the (s, u) rows, as the direct model has it.
    const double biasShare = c.squaredNorm() * options.initialBiasVarianceDps2;
    initialCommonVarianceDps2_ = biasShare + options.initialRateVarianceDps2;
    initialCrossCovarianceDps2_ = -biasShare;

    const Eigen::Index models = bankQOmegaDegH_.size();
    for (Eigen::ArrayXd* a : {&commonDps_, &meanBiasDps_, &commonVarianceEstDps2_,
                              &crossCovarianceDps2_, &commonSpreadDps_, &biasSpreadDps_, &prior_,
                              &stay_, &innovationDps_, &innovationVarianceDps2_}) {
        a->resize(models);
    }
    probability_.resize(models);
    reset();
}

void AdaptiveDirectFilter::reset() {
    commonDps_.setZero();
    meanBiasDps_.setZero();
    commonVarianceEstDps2_.setConstant(initialCommonVarianceDps2_);
    crossCovarianceDps2_.setConstant(initialCrossCovarianceDps2_);
    probability_.setConstant(1.0 / static_cast<double>(probability_.size()));
    samples_ = 0;
}

double AdaptiveDirectFilter::qOmegaDegH() const {
    return std::exp((probability_.array() * logQOmega_).sum());
}

void AdaptiveDirectFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                   Eigen::Ref<Eigen::VectorXd> estimateDps) {
    checkFusionBlock(kModelName, gyroCount(), ratesDps, estimateDps.size());
    for (Eigen::Index k = 0; k < ratesDps.cols(); ++k) {
        estimateDps(k) = step(ratesDps.col(k));
    }
}

void AdaptiveDirectFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                   Eigen::Ref<Eigen::VectorXd> estimateDps,
                                   Eigen::Ref<Eigen::VectorXd> qOmegaDegH) {
    checkFusionBlock(kModelName, gyroCount(), ratesDps, estimateDps.size());
    checkFusionBlock(std::string(kModelName) + " q_omega", gyroCount(), ratesDps,
                     qOmegaDegH.size());
    for (Eigen::Index k = 0; k < ratesDps.cols(); ++k) {
        estimateDps(k) = step(ratesDps.col(k));
        qOmegaDegH(k) = this->qOmegaDegH();
    }
}

double AdaptiveDirectFilter::step(const Eigen::Ref<const Eigen::VectorXd>& ratesDps) {
    if (samples_ == 0 && initialState_ == InitialStateMode::FirstSample) {
        // Biases 0 and omega = the plain mean of the first sample, as the direct model starts.
        commonDps_.setConstant(ratesDps.mean());
    }
    const double commonReadingDps = commonWeights_.dot(ratesDps);
    const auto mu = probability_.array();
    const double p = switchProbability_;
    const double restart = p / static_cast<double>(mu.size());

    // IMM mixing with the fixed-share transitions pi_ij = (1 - p) delta_ij + p / M: model j
    // starts from x0_j = xbar + a_j (x_j - xbar), a_j = (1 - p) mu_j / prior_j, and
    // P0_j = a_j P_j + (1 - a_j) G + a_j (1 - a_j) d_j d_j^T, with xbar and G the whole mix's
    // mean and covariance and d_j = x_j - xbar. Every term is >= 0: no cancellation, O(M).
    const double commonMeanDps = (mu * commonDps_).sum();
    const double biasMeanDps = (mu * meanBiasDps_).sum();
    commonSpreadDps_ = commonDps_ - commonMeanDps;
    biasSpreadDps_ = meanBiasDps_ - biasMeanDps;
    const double mixCommonVariance =
        (mu * (commonVarianceEstDps2_ + commonSpreadDps_.square())).sum();
    const double mixCrossCovariance =
        (mu * (crossCovarianceDps2_ + commonSpreadDps_ * biasSpreadDps_)).sum();
    prior_ = (1.0 - p) * mu + restart;
    stay_ = (1.0 - p) * mu / prior_;
    commonDps_ = commonMeanDps + stay_ * commonSpreadDps_;
    meanBiasDps_ = biasMeanDps + stay_ * biasSpreadDps_;
    commonVarianceEstDps2_ = stay_ * commonVarianceEstDps2_ + (1.0 - stay_) * mixCommonVariance +
                             stay_ * (1.0 - stay_) * commonSpreadDps_.square();
    crossCovarianceDps2_ = stay_ * crossCovarianceDps2_ + (1.0 - stay_) * mixCrossCovariance +
                           stay_ * (1.0 - stay_) * commonSpreadDps_ * biasSpreadDps_;

    // Predict: s takes the bias share and the rate's random walk, u the bias share with the
    // opposite sign (u = -c^T b).
    commonVarianceEstDps2_ += commonIncrementDps2_;
    crossCovarianceDps2_ -= biasCommonIncrementDps2_;

    // Update on m = s + v, var(v) = r. Posterior variances as P r / S: no cancellation even
    // when P is far larger than r.
    const double r = commonVarianceDps2_;
    innovationDps_ = commonReadingDps - commonDps_;
    innovationVarianceDps2_ = commonVarianceEstDps2_ + r;
    commonDps_ += commonVarianceEstDps2_ / innovationVarianceDps2_ * innovationDps_;
    meanBiasDps_ += crossCovarianceDps2_ / innovationVarianceDps2_ * innovationDps_;
    commonVarianceEstDps2_ *= r / innovationVarianceDps2_;
    crossCovarianceDps2_ *= r / innovationVarianceDps2_;

    // Model probabilities: prior times the Gaussian likelihood of the innovation. The
    // exponents are shifted by their smallest, so the likeliest model never underflows.
    // stay_ is free again and holds the squared normalised innovations.
    stay_ = innovationDps_.square() / innovationVarianceDps2_;
    const double smallest = stay_.minCoeff();
    prior_ *= (-0.5 * (stay_ - smallest)).exp() * innovationVarianceDps2_.rsqrt();
    probability_ = (prior_ / prior_.sum()).matrix();
    ++samples_;
    return (probability_.array() * (commonDps_ + meanBiasDps_)).sum();
}

} // namespace vgyro
