#include "core/filters/kalman_fusion_filter.hpp"

#include "core/filters/kalman_engine.hpp"

#include <stdexcept>

namespace vgyro {

KalmanFusionFilter::KalmanFusionFilter(std::string modelName, const ScalarMeasurementModel& model,
                                       bool steadyStateFastPath)
    : modelName_(std::move(modelName))
    , gyroCount_(model.readingCount())
    , engine_(detail::makeKalmanEngine(model, steadyStateFastPath)) {}

KalmanFusionFilter::~KalmanFusionFilter() = default;

void KalmanFusionFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                 Eigen::Ref<Eigen::VectorXd> estimateDps) {
    run(ratesDps, estimateDps, false);
}

void KalmanFusionFilter::processWithLikelihood(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                                               Eigen::Ref<Eigen::VectorXd> estimateDps) {
    run(ratesDps, estimateDps, true);
}

void KalmanFusionFilter::run(const Eigen::Ref<const Eigen::MatrixXd>& ratesDps,
                             Eigen::Ref<Eigen::VectorXd> estimateDps, bool withLikelihood) {
    if (ratesDps.rows() != gyroCount_) {
        throw std::invalid_argument(modelName_ + " filter: block has " +
                                    std::to_string(ratesDps.rows()) + " channels, the array has " +
                                    std::to_string(gyroCount_));
    }
    if (estimateDps.size() != ratesDps.cols()) {
        throw std::invalid_argument(modelName_ + " filter: output has room for " +
                                    std::to_string(estimateDps.size()) +
                                    " samples, the block has " + std::to_string(ratesDps.cols()));
    }
    if (ratesDps.cols() == 0) {
        return;
    }
    if (engine_->sampleCount() == 0) {
        beforeFirstSample(ratesDps);
    }
    if (withLikelihood) {
        engine_->processWithLikelihood(ratesDps, estimateDps);
    } else {
        engine_->process(ratesDps, estimateDps);
    }
}

void KalmanFusionFilter::beforeFirstSample(const Eigen::Ref<const Eigen::MatrixXd>&) {}
void KalmanFusionFilter::reset() {
    engine_->reset();
}
bool KalmanFusionFilter::isSteady() const {
    return engine_->isSteady();
}
long long KalmanFusionFilter::sampleCount() const {
    return engine_->sampleCount();
}
long long KalmanFusionFilter::steadySinceSample() const {
    return engine_->steadySinceSample();
}

} // namespace vgyro
