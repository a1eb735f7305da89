#pragma once
// What the two fusion models share: a Kalman engine of the right size behind the
// FusionFilter interface, with the block checks.

#include "core/filters/fusion_filter.hpp"
#include "core/filters/scalar_measurement_model.hpp"

#include <memory>
#include <string>

namespace vgyro {

namespace detail {
class KalmanEngine;
}

class KalmanFusionFilter : public FusionFilter {
public:
    ~KalmanFusionFilter() override;

    void process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                 Eigen::Ref<Eigen::VectorXd> estimateDps) override;
    void reset() override;
    int gyroCount() const override { return gyroCount_; }
    bool isSteady() const override;
    long long sampleCount() const override;
    long long steadySinceSample() const override;

protected:
    KalmanFusionFilter(std::string modelName, const ScalarMeasurementModel& model,
                       bool steadyStateFastPath);
    // Called with the first block after construction or reset, before it is filtered.
    virtual void beforeFirstSample(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps);
    // process, also adding the samples' innovation cost (engine().innovationCost()).
    void processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                               Eigen::Ref<Eigen::VectorXd> estimateDps);
    detail::KalmanEngine& engine() { return *engine_; }
    const detail::KalmanEngine& engine() const { return *engine_; }

private:
    void run(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
             Eigen::Ref<Eigen::VectorXd> estimateDps, bool withLikelihood);

    std::string modelName_;
    int gyroCount_;
    std::unique_ptr<detail::KalmanEngine> engine_;
};

} // namespace vgyro
