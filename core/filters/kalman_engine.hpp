#pragma once
// Type-erased handle on an ArrayKalmanEngine of the right fixed size.

#include "core/filters/scalar_measurement_model.hpp"

#include <Eigen/Core>
#include <memory>
#include <optional>

namespace vgyro::detail {

// Automatic: the time-varying filter keeps its covariance as independent blocks where the model
// has them (identical gyros; covariance_blocks.hpp), else dense. Dense: always dense (the
// reference the block path is tested against).
enum class CovarianceLayout { Automatic, Dense };

class KalmanEngine {
public:
    virtual ~KalmanEngine() = default;
    virtual void process(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                         Eigen::Ref<Eigen::VectorXd> estimate) = 0;
    // process, also adding each sample's log det S + v^T S^-1 v to innovationCost.
    virtual void processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& readings,
                                       Eigen::Ref<Eigen::VectorXd> estimate) = 0;
    virtual double innovationCost() const = 0;
    virtual void reset() = 0;
    virtual void setInitialState(const Eigen::VectorXd& x0) = 0;
    virtual void setRateIncrementVariance(double q) = 0;
    virtual bool isSteady() const = 0;
    virtual bool hasCovarianceBlocks() const = 0;
    virtual long long sampleCount() const = 0;
    virtual long long steadySinceSample() const = 0;
    virtual Eigen::VectorXd state() const = 0;
    virtual Eigen::MatrixXd covariance() const = 0;
    virtual std::optional<ModalForm> modalForm() const = 0;
};

// Picks fixed-size Eigen types for 2 <= N <= 8 gyros and dynamic ones beyond. The model
// must have S = N + 1 states and M = N measurements (direct model) or S = N states and
// M = N - 1 measurements (differencing model).
std::unique_ptr<KalmanEngine>
makeKalmanEngine(const ScalarMeasurementModel& model, bool steadyStateFastPath,
                 CovarianceLayout layout = CovarianceLayout::Automatic);

} // namespace vgyro::detail
