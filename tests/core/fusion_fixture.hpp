#pragma once
// The turntable swing preset as fusion requests, shared by the fusion tests.

#include "core/analysis/fusion_report.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "core/sim/scenarios.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace vgyro::test {

struct Swing {
    Scenario scenario = vgyro::scenario("table5-turntable-swing", 7);
    std::shared_ptr<const Recording> recording =
        std::make_shared<const Recording>(simulateArray(scenario.spec));
    std::shared_ptr<const GyroArrayModel> array =
        std::make_shared<const GyroArrayModel>(scenario.spec.array);

    FusionRequest request(double qOmega) const {
        FusionRequest r;
        r.recording = recording;
        r.array = array;
        r.reference.kind = ReferenceSignal::recordingColumn();
        r.qOmega = qOmega;
        r.dataRevision = 1;
        return r;
    }
};

inline const EstimateRow& rowLabelled(const FusionReport& report, const std::string& label) {
    for (const EstimateRow& row : report.rows) {
        if (row.label == label) {
            return row;
        }
    }
    throw std::runtime_error("no row " + label);
}

// An hour of the static preset (six gyros at 200 Hz) with the time-varying filters
// throughout: a run that takes long enough to be interrupted.
inline FusionRequest longStaticRequest() {
    Scenario hour = vgyro::scenario("static", 3);
    hour.spec.durationS = 3600.0;
    FusionRequest request;
    request.recording = std::make_shared<const Recording>(simulateArray(hour.spec));
    request.array = std::make_shared<const GyroArrayModel>(hour.spec.array);
    request.options.steadyStateFastPath = false;
    request.dataRevision = 1;
    return request;
}

} // namespace vgyro::test
