#pragma once
// Model 2 of the paper: the differencing estimated model. States b_1 .. b_N, measured
// through the N-1 differences D y (the rate cancels, R2 = D R D^T); then
// omega_hat = mean(y - b_hat) (paper eq. 19). It has no q_omega.

#include "core/filters/filter_options.hpp"
#include "core/filters/kalman_fusion_filter.hpp"
#include "core/filters/scalar_measurement_model.hpp"
#include "core/model/gyro_array.hpp"

namespace vgyro {

ScalarMeasurementModel differencingModel(const GyroArrayModel& array, const FilterOptions& options);

class DifferencingFilter final : public KalmanFusionFilter {
public:
    explicit DifferencingFilter(const GyroArrayModel& array, const FilterOptions& options = {});

    // Bias estimates b_1 .. b_N in deg/s.
    Eigen::VectorXd biasEstimate() const;
};

// True when the differencing output is exactly the plain mean of the gyros: the mean bias
// is unobservable, so with equal RRW and equal initial bias variance it never moves.
bool differencingEqualsPlainMean(const GyroArrayModel& array);

} // namespace vgyro
