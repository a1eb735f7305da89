#include "core/pipeline/fusion_result.hpp"

namespace vgyro {

SeriesView gyroErrorView(const FusionResultPtr& result, int gyro) {
    if (!result->referenceDps) {
        return {};
    }
    const Recording& recording = *result->request.recording;
    return {result,
            recording.timeS.data(),
            recording.ratesDps.data() + gyro,
            recording.sampleCount(),
            recording.gyroCount(),
            result->referenceDps->data()};
}

} // namespace vgyro
