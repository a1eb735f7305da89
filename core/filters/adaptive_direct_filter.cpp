#include "core/filters/adaptive_direct_filter.hpp"

#include "core/filters/differencing_filter.hpp"
#include "core/filters/kalman_engine.hpp"
#include "core/filters/measurement_split.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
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

namespace {

// The array's rate subsystem (adaptive_direct_filter.hpp): the common-mode weights c and
// variance, the mean-bias weights g and the mean bias's PSD s_b^2.
struct RateSubsystem {
    Eigen::VectorXd commonWeights;
    double commonVarianceDps2 = 0.0;
    Eigen::VectorXd meanBiasWeights;
    double meanBiasPsd = 0.0; // [(deg/s)^2/s]

    explicit RateSubsystem(const GyroArrayModel& array) {
        const MeasurementSplit split(array.measurementCovariancePerSample());
        commonWeights = split.commonWeights();
        commonVarianceDps2 = split.commonVarianceDps2();
        const Eigen::ArrayXd psd = array.biasPsd().array();
        if (psd.minCoeff() > 0.0) {
            const double precision = psd.inverse().sum();
            meanBiasWeights = (psd.inverse() / precision).matrix();
            meanBiasPsd = 1.0 / precision;
        } else {
            // Gyros without drift pin the mean bias: it is theirs, and it does not move.
            const Eigen::ArrayXd still = (psd == 0.0).cast<double>();
            meanBiasWeights = (still / still.sum()).matrix();
        }
    }

    // Both weight vectors sum to 1, so an absolute tolerance is a relative one.
    bool weightsAgree() const {
        return (commonWeights - meanBiasWeights).cwiseAbs().maxCoeff() <= 1e-12;
    }
};

// The differencing model of the array with the output c^T y - (c - g)^T b_hat; none when c = g.
std::unique_ptr<detail::KalmanEngine> relativeBiasFilter(const GyroArrayModel& array,
                                                         const FilterOptions& options) {
    const RateSubsystem rate(array);
    if (rate.weightsAgree()) {
        return nullptr;
    }
    ScalarMeasurementModel model = differencingModel(array, options);
    model.outputFromState =
        -model.toPhysicalState.transpose() * (rate.commonWeights - rate.meanBiasWeights);
    model.outputFromReading = rate.commonWeights;
    return detail::makeKalmanEngine(model, options.steadyStateFastPath);
}

detail::CommonModeModel commonModeModel(const GyroArrayModel& array, const FilterOptions& options) {
    const RateSubsystem rate(array);
    // P0 = X diag(P0_b, P0_omega) X^T in the rows of sigma = omega + g^T b and beta = g^T b.
    const double biasShare = rate.meanBiasWeights.squaredNorm() * options.initialBiasVarianceDps2;
    detail::CommonModeModel model;
    model.readingVarianceDps2 = rate.commonVarianceDps2;
    model.meanBiasIncrementDps2 = rate.meanBiasPsd * array.samplePeriodS();
    model.samplePeriodS = array.samplePeriodS();
    model.initialCommonVarianceDps2 = options.initialRateVarianceDps2 + biasShare;
    model.initialCrossCovarianceDps2 = biasShare;
    return model;
}

double switchProbability(const AdaptiveOptions& adaptive, const GyroArrayModel& array) {
    return -std::expm1(-adaptive.switchRatePerS * array.samplePeriodS());
}

// validate() first, in the constructor's initialiser list.
const FilterOptions& validated(const FilterOptions& options) {
    validate(options);
    return options;
}

} // namespace

bool adaptiveBankIsExact(const GyroArrayModel& array) {
    return RateSubsystem(array).weightsAgree();
}

AdaptiveDirectFilter::AdaptiveDirectFilter(const GyroArrayModel& array,
                                           const AdaptiveOptions& adaptive,
                                           const FilterOptions& options)
    : gyroCount_(array.gyroCount())
    , bankQOmegaDegH_(qOmegaBankDegH(adaptive))
    , initialState_(validated(options).initialState)
    , commonWeights_(RateSubsystem(array).commonWeights)
    , relativeBias_(relativeBiasFilter(array, options))
    , bank_(commonModeModel(array, options), bankQOmegaDegH_, switchProbability(adaptive, array)) {}

AdaptiveDirectFilter::~AdaptiveDirectFilter() = default;

void AdaptiveDirectFilter::reset() {
    if (relativeBias_) {
        relativeBias_->reset();
    }
    bank_.reset(0.0);
    samples_ = 0;
}

void AdaptiveDirectFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                   Eigen::Ref<Eigen::VectorXd> estimateDps) {
    checkFusionBlock(kModelName, gyroCount_, ratesDps, estimateDps.size());
    if (!prepareBlock(ratesDps)) {
        return;
    }
    for (Eigen::Index k = 0; k < ratesDps.cols(); ++k) {
        estimateDps(k) = bank_.step(commonReadingDps_(k));
    }
    samples_ += ratesDps.cols();
}

void AdaptiveDirectFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                   Eigen::Ref<Eigen::VectorXd> estimateDps,
                                   Eigen::Ref<Eigen::VectorXf> qOmegaDegH) {
    checkFusionBlock(kModelName, gyroCount_, ratesDps, estimateDps.size());
    checkFusionBlock(std::string(kModelName) + " q_omega", gyroCount_, ratesDps, qOmegaDegH.size());
    if (!prepareBlock(ratesDps)) {
        return;
    }
    for (Eigen::Index k = 0; k < ratesDps.cols(); ++k) {
        estimateDps(k) = bank_.step(commonReadingDps_(k));
        qOmegaDegH(k) = static_cast<float>(bank_.qOmegaDegH());
    }
    samples_ += ratesDps.cols();
}

bool AdaptiveDirectFilter::prepareBlock(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps) {
    const Eigen::Index count = ratesDps.cols();
    if (count == 0) {
        return false;
    }
    if (samples_ == 0 && initialState_ == InitialStateMode::FirstSample) {
        // Biases 0 and omega = the plain mean of the first sample, as the direct model starts.
        bank_.reset(ratesDps.col(0).mean());
    }
    if (commonReadingDps_.size() < count) {
        commonReadingDps_.resize(count);
    }
    if (relativeBias_) {
        relativeBias_->process(ratesDps, commonReadingDps_.head(count));
    } else {
        // Column by column: the same bits whatever the block sizes.
        for (Eigen::Index k = 0; k < count; ++k) {
            commonReadingDps_(k) = commonWeights_.dot(ratesDps.col(k));
        }
    }
    return true;
}

} // namespace vgyro
