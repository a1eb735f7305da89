#pragma once
// The turntable swing preset as fusion requests, shared by the fusion tests.

#include "analysis/fusion_report.hpp"
#include "sim/scenarios.hpp"
#include "ui/fusion/fusion_request.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace vgyro::ui::testing {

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

} // namespace vgyro::ui::testing
