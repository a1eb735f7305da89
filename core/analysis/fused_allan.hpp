#pragma once
// Allan deviation of what the fusion produces (issue 5): per gyro, for the plain mean of the
// gyros, and for both models' fused outputs, from one static recording.

#include "core/analysis/allan.hpp"
#include "core/analysis/noise_fit.hpp"
#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"

#include <string_view>
#include <vector>

namespace vgyro {

inline constexpr std::string_view kDirectFusedLabel = "direct";
inline constexpr std::string_view kDifferencingFusedLabel = "differencing";

// Appends to curves (the recording's own, from recordingAllanCurves) the curves of the
// direct model's output at qOmega [deg/h] (kDirectFusedLabel) and of the differencing
// model's (kDifferencingFusedLabel), both filters run over the whole recording with the
// given array model and options. Throws std::invalid_argument when the array does not match
// the recording and as overlappingAllanDeviation.
void appendFusedAllanCurves(std::vector<ChannelAllanCurve>& curves, const Recording& recording,
                            const GyroArrayModel& array, double qOmega,
                            const FilterOptions& options, const AllanOptions& allanOptions = {});

// The same curves of estimates the caller already has (a fusion result's, over the whole
// recording at fsHz): the filters are not run again. Throws std::invalid_argument as
// overlappingAllanDeviation.
void appendFusedAllanCurves(std::vector<ChannelAllanCurve>& curves,
                            const Eigen::VectorXd& directDps,
                            const Eigen::VectorXd& differencingDps, double fsHz,
                            const AllanOptions& allanOptions = {});

// recordingAllanCurves (every gyro, then kMeanOfGyrosLabel), then appendFusedAllanCurves.
std::vector<ChannelAllanCurve> fusedAllanCurves(const Recording& recording,
                                                const GyroArrayModel& array, double qOmega,
                                                const FilterOptions& options,
                                                const AllanOptions& allanOptions = {});

// The array model a static recording identifies: per gyro the ARW and RRW fitted on its
// curve (NoiseFit), and the ARW correlation of the rates (arwCorrelation). gyroCurves holds
// the recording's gyro curves in channel order. Throws std::invalid_argument naming the gyro
// whose curve has no -1/2 or no +1/2 region.
GyroArrayModel identifiedArrayModel(const Recording& recording,
                                    const std::vector<ChannelAllanCurve>& gyroCurves,
                                    const NoiseFitOptions& fitOptions = {});

} // namespace vgyro
