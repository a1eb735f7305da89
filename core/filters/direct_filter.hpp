#pragma once
// Model 1 of the paper: the direct estimated model. States [b_1 .. b_N, omega], all random
// walks; omega's density sigma_omega = q_omega / 3600 is the tuning parameter.

#include "filters/filter_options.hpp"
#include "filters/fusion_filter.hpp"
#include "filters/scalar_measurement_model.hpp"
#include "model/gyro_array.hpp"

#include <memory>

namespace vgyro {

namespace detail {
class KalmanEngine;
}

// The direct model as scalar measurements: N-1 whitened differences and the common mode.
ScalarMeasurementModel directModel(const GyroArrayModel& array, double qOmega,
                                   const FilterOptions& options);

class DirectFilter final : public FusionFilter {
public:
    // qOmega in the paper's unit ("deg/h"); throws std::invalid_argument unless > 0.
    DirectFilter(const GyroArrayModel& array, double qOmega, const FilterOptions& options = {});
    ~DirectFilter() override;

    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps) override;
    void reset() override;
    int gyroCount() const override { return gyroCount_; }
    bool isSteady() const override;
    long long sampleCount() const override;
    long long steadySinceSample() const override;

    // Takes effect from the next sample; the state and covariance carry on.
    void setQOmega(double qOmega);
    double qOmega() const { return qOmega_; }
    // [b_1 .. b_N, omega] in deg/s.
    Eigen::VectorXd state() const;

private:
    int gyroCount_;
    double fsHz_;
    double qOmega_;
    FilterOptions options_;
    std::unique_ptr<detail::KalmanEngine> engine_;
};

// Throws std::invalid_argument unless q_omega is finite and > 0.
void validateQOmega(double qOmega);

} // namespace vgyro
