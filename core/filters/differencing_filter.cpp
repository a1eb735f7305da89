#include "core/filters/differencing_filter.hpp"

#include "core/filters/kalman_engine.hpp"
#include "core/filters/measurement_split.hpp"

#include <Eigen/LU>
#include <stdexcept>

namespace vgyro {

ScalarMeasurementModel differencingModel(const GyroArrayModel& array,
                                         const FilterOptions& options) {
    validate(options);
    const int n = array.gyroCount();
    const MeasurementSplit split(array.measurementCovariancePerSample());

    // Coordinates xi = X^-1 b = [W b; c^T b]: the N-1 whitened differences the filter
    // measures and the unobservable mean bias.
    Eigen::MatrixXd fromPhysical(n, n);
    fromPhysical << split.differenceWeights(), split.commonWeights().transpose();
    const Eigen::MatrixXd toPhysical = fromPhysical.inverse();

    ScalarMeasurementModel model;
    model.readingTransform = split.differenceWeights();
    model.noiseVariance = Eigen::VectorXd::Ones(n - 1);
    model.processCovariance = fromPhysical *
                              (array.biasPsd() * array.samplePeriodS()).asDiagonal() *
                              fromPhysical.transpose();
    // omega_hat = mean(y - b_hat) (paper eq. 19), b_hat = X xi.
    model.outputFromState = -toPhysical.transpose() * Eigen::VectorXd::Constant(n, 1.0 / n);
    model.outputFromReading = Eigen::VectorXd::Constant(n, 1.0 / n);
    model.toPhysicalState = toPhysical;
    model.initialState = Eigen::VectorXd::Zero(n);
    model.initialCovariance =
        options.initialBiasVarianceDps2 * fromPhysical * fromPhysical.transpose();
    return model;
}

DifferencingFilter::DifferencingFilter(const GyroArrayModel& array, const FilterOptions& options)
    : KalmanFusionFilter("differencing", differencingModel(array, options),
                         options.steadyStateFastPath) {}

Eigen::VectorXd DifferencingFilter::biasEstimate() const {
    return engine().state();
}

bool differencingEqualsPlainMean(const GyroArrayModel& array) {
    const Eigen::VectorXd psd = array.biasPsd();
    return (psd.array() == psd(0)).all();
}

} // namespace vgyro
