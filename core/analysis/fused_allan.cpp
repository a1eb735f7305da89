#include "core/analysis/fused_allan.hpp"

#include "core/analysis/fusion_report.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"

#include <future>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro {

void appendFusedAllanCurves(std::vector<ChannelAllanCurve>& curves, const Recording& recording,
                            const GyroArrayModel& array, double qOmega,
                            const FilterOptions& options, const AllanOptions& allanOptions) {
    if (array.gyroCount() != recording.gyroCount() || array.fsHz() != recording.fsHz) {
        throw std::invalid_argument(
            "fused Allan deviation: the array model (" + std::to_string(array.gyroCount()) +
            " gyros) does not match the recording (" + std::to_string(recording.gyroCount()) +
            " gyros) or its sample rate differs");
    }
    // The differencing model on a thread of its own meanwhile (a future's destructor waits
    // for it if the direct model throws).
    std::future<Eigen::VectorXd> differencing = std::async(std::launch::async, [&] {
        DifferencingFilter filter(array, options);
        return runFilter(filter, recording);
    });
    DirectFilter direct(array, qOmega, options);
    const Eigen::VectorXd directDps = runFilter(direct, recording);
    appendFusedAllanCurves(curves, directDps, differencing.get(), recording.fsHz, allanOptions);
}

void appendFusedAllanCurves(std::vector<ChannelAllanCurve>& curves,
                            const Eigen::VectorXd& directDps,
                            const Eigen::VectorXd& differencingDps, double fsHz,
                            const AllanOptions& allanOptions) {
    // The differencing curve on a thread of its own meanwhile.
    std::future<AllanCurve> differencing = std::async(std::launch::async, [&] {
        return overlappingAllanDeviation(differencingDps, fsHz, allanOptions);
    });
    curves.push_back(
        {std::string(kDirectFusedLabel), overlappingAllanDeviation(directDps, fsHz, allanOptions)});
    curves.push_back({std::string(kDifferencingFusedLabel), differencing.get()});
}

std::vector<ChannelAllanCurve> fusedAllanCurves(const Recording& recording,
                                                const GyroArrayModel& array, double qOmega,
                                                const FilterOptions& options,
                                                const AllanOptions& allanOptions) {
    std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording, allanOptions);
    appendFusedAllanCurves(curves, recording, array, qOmega, options, allanOptions);
    return curves;
}

GyroArrayModel identifiedArrayModel(const Recording& recording,
                                    const std::vector<ChannelAllanCurve>& gyroCurves,
                                    const NoiseFitOptions& fitOptions) {
    if (static_cast<int>(gyroCurves.size()) < recording.gyroCount()) {
        throw std::invalid_argument("noise identification: one Allan curve per gyro is needed");
    }
    std::vector<GyroNoise> gyros;
    for (int g = 0; g < recording.gyroCount(); ++g) {
        const ChannelAllanCurve& channel = gyroCurves[static_cast<std::size_t>(g)];
        const NoiseFit fit = fitNoise(channel.curve, fitOptions);
        if (!fit.arw || !fit.rrw) {
            throw std::invalid_argument(
                "noise identification: the Allan curve of " + channel.label + " has no " +
                (fit.arw ? "+1/2 (RRW) region (" + fit.rrwMissingReason + ")"
                         : std::string("-1/2 (ARW) region")) +
                ", so its noise cannot be fitted; give the noise parameters by hand");
        }
        gyros.push_back({fit.arw->arwDpsPerSqrtHz, fit.rrw->rrwDpsPerSqrtS});
    }
    return GyroArrayModel(std::move(gyros), recording.fsHz, arwCorrelation(recording));
}

} // namespace vgyro
