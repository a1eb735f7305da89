#pragma once
// Model 1 of the paper: the direct estimated model. States [b_1 .. b_N, omega], all random
// walks; omega's density sigma_omega = q_omega / 3600 is the tuning parameter.

#include "core/filters/filter_options.hpp"
#include "core/filters/kalman_fusion_filter.hpp"
#include "core/filters/scalar_measurement_model.hpp"
#include "core/model/gyro_array.hpp"

namespace vgyro {

// The direct model as scalar measurements: N-1 whitened differences and the common mode.
ScalarMeasurementModel directModel(const GyroArrayModel& array, double qOmega,
                                   const FilterOptions& options);

class DirectFilter final : public KalmanFusionFilter {
public:
    // qOmega in the paper's unit ("deg/h"); throws std::invalid_argument unless > 0.
    DirectFilter(const GyroArrayModel& array, double qOmega, const FilterOptions& options = {});

    // Takes effect from the next sample; the state and covariance carry on.
    void setQOmega(double qOmega);
    double qOmega() const { return qOmega_; }
    // [b_1 .. b_N, omega] in deg/s.
    Eigen::VectorXd state() const;

    // process, also adding the block to the Gaussian log-likelihood of the readings.
    void processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                               Eigen::Ref<Eigen::VectorXd> estimateDps);
    // ln p(y_k, k in the blocks given to processWithLikelihood | the samples before them),
    // with y in deg/s: sum_k -1/2 (ln det S_k + v_k^T S_k^-1 v_k + N ln 2 pi) over the
    // innovations of the decorrelated readings z = T y, plus ln |det T| per sample (the
    // change of variables; T is fixed, so this does not depend on q_omega). 0 before any.
    double logLikelihood() const;
    void reset() override;

private:
    DirectFilter(const GyroArrayModel& array, double qOmega, const FilterOptions& options,
                 const ScalarMeasurementModel& model);
    void beforeFirstSample(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps) override;

    double logAbsDetTransform_; // ln |det T| of the readings' decorrelating transform
    long long likelihoodSamples_ = 0;
    double fsHz_;
    double qOmega_;
    InitialStateMode initialState_;
};

// Throws std::invalid_argument unless q_omega is finite and > 0.
void validateQOmega(double qOmega);

} // namespace vgyro
