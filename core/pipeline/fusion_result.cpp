#include "core/pipeline/fusion_result.hpp"

namespace vgyro {

SeriesView gyroErrorView(const FusionResultPtr& result, int gyro) {
    if (!result->referenceDps) {
        return {};
    }
    const Recording& recording = *result->request.recording;
    return {result,
            recording.timeS.ref(),
            recording.ratesDps.data() + gyro,
            recording.sampleCount(),
            recording.gyroCount(),
            result->referenceDps->data()};
}

const std::shared_ptr<const Eigen::VectorXd>& estimateOf(const FusionResult& result,
                                                         FusedModel model) {
    switch (model) {
    case FusedModel::Direct:
        return result.directDps;
    case FusedModel::Differencing:
        return result.differencingDps;
    case FusedModel::Adaptive:
        break;
    }
    return result.adaptiveDps;
}

SeriesView estimateErrorView(const FusionResultPtr& result, FusedModel model) {
    const std::shared_ptr<const Eigen::VectorXd>& estimate = estimateOf(*result, model);
    if (!result->referenceDps || !estimate) {
        return {};
    }
    return {result,
            result->request.recording->timeS.ref(),
            estimate->data(),
            estimate->size(),
            1,
            result->referenceDps->data()};
}

} // namespace vgyro
