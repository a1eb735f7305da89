#include "core/filters/direct_filter.hpp"

#include "core/filters/kalman_engine.hpp"
#include "core/filters/measurement_split.hpp"
#include "core/model/units.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vgyro {

namespace {

double rateIncrementVariance(double qOmega, double fsHz) {
    const double sigmaOmega = units::qOmegaToSigmaOmegaDpsPerSqrtS(qOmega);
    return sigmaOmega * sigmaOmega / fsHz;
}

} // namespace

void validateQOmega(double qOmega) {
    if (!(qOmega > 0.0) || !std::isfinite(qOmega)) {
        throw std::invalid_argument("q_omega must be > 0 (paper unit deg/h)");
    }
}

ScalarMeasurementModel directModel(const GyroArrayModel& array, double qOmega,
                                   const FilterOptions& options) {
    validateQOmega(qOmega);
    validate(options);
    const int n = array.gyroCount();
    const MeasurementSplit split(array.measurementCovariancePerSample());
    const Eigen::MatrixXd& w = split.differenceWeights();
    const Eigen::VectorXd& c = split.commonWeights();

    // Coordinates xi = X^-1 [b; omega] = [W b; c^T b + omega; -c^T b]: the N-1 whitened
    // differences, the common mode (which alone carries the rate's random walk) and the
    // unobservable mean bias. omega = xi_N-1 + xi_N.
    Eigen::MatrixXd fromPhysical = Eigen::MatrixXd::Zero(n + 1, n + 1);
    fromPhysical.topLeftCorner(n - 1, n) = w;
    fromPhysical.block(n - 1, 0, 1, n) = c.transpose();
    fromPhysical(n - 1, n) = 1.0;
    fromPhysical.block(n, 0, 1, n) = -c.transpose();

    Eigen::VectorXd physicalProcess = Eigen::VectorXd::Zero(n + 1);
    physicalProcess.head(n) = array.biasPsd() * array.samplePeriodS();
    Eigen::VectorXd physicalP0 = Eigen::VectorXd::Constant(n + 1, options.initialBiasVarianceDps2);
    physicalP0(n) = options.initialRateVarianceDps2;

    ScalarMeasurementModel model;
    model.readingTransform.resize(n, n);
    model.readingTransform << w, c.transpose();
    model.noiseVariance = Eigen::VectorXd::Ones(n);
    model.noiseVariance(n - 1) = split.commonVarianceDps2();
    model.processCovariance =
        fromPhysical * physicalProcess.asDiagonal() * fromPhysical.transpose();
    model.rateState = n - 1;
    model.rateIncrementVariance = rateIncrementVariance(qOmega, array.fsHz());
    model.outputFromState = Eigen::VectorXd::Zero(n + 1);
    model.outputFromState.tail(2).setOnes();
    model.outputFromReading = Eigen::VectorXd::Zero(n);
    model.toPhysicalState = fromPhysical.inverse();
    model.initialState = Eigen::VectorXd::Zero(n + 1);
    model.initialCovariance = fromPhysical * physicalP0.asDiagonal() * fromPhysical.transpose();
    return model;
}

DirectFilter::DirectFilter(const GyroArrayModel& array, double qOmega, const FilterOptions& options)
    : DirectFilter(array, qOmega, options, directModel(array, qOmega, options)) {}

DirectFilter::DirectFilter(const GyroArrayModel& array, double qOmega, const FilterOptions& options,
                           const ScalarMeasurementModel& model)
    : KalmanFusionFilter("direct", model, options.steadyStateFastPath)
    , logAbsDetTransform_(std::log(std::abs(model.readingTransform.determinant())))
    , fsHz_(array.fsHz())
    , qOmega_(qOmega)
    , initialState_(options.initialState) {}

void DirectFilter::beforeFirstSample(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps) {
    if (initialState_ == InitialStateMode::FirstSample) {
        // Biases 0, omega = mean of the first sample: in xi coordinates only the common
        // mode (xi_N-1 = c^T b + omega) is non-zero.
        Eigen::VectorXd xi0 = Eigen::VectorXd::Zero(gyroCount() + 1);
        xi0(gyroCount() - 1) = ratesDps.col(0).mean();
        engine().setInitialState(xi0);
    }
}

Eigen::VectorXd DirectFilter::state() const {
    return engine().state();
}

void DirectFilter::processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                         Eigen::Ref<Eigen::VectorXd> estimateDps) {
    KalmanFusionFilter::processWithLikelihood(ratesDps, estimateDps);
    likelihoodSamples_ += ratesDps.cols();
}

void DirectFilter::reset() {
    KalmanFusionFilter::reset();
    likelihoodSamples_ = 0;
}

double DirectFilter::logLikelihood() const {
    const auto samples = static_cast<double>(likelihoodSamples_);
    const double perSampleConstant = gyroCount() * std::log(2.0 * std::numbers::pi);
    return -0.5 * (engine().innovationCost() + samples * perSampleConstant) +
           samples * logAbsDetTransform_;
}

void DirectFilter::setQOmega(double qOmega) {
    validateQOmega(qOmega);
    qOmega_ = qOmega;
    engine().setRateIncrementVariance(rateIncrementVariance(qOmega, fsHz_));
}

} // namespace vgyro
