#include "io/recording_columns.hpp"

#include "io/csv_reader.hpp"
#include "io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace vgyro::io {
namespace {

constexpr double kFsRelativeTolerance = 0.01; // given fs vs. median time step
constexpr double kGapFactor = 1.5;            // a step > 1.5 T is a gap
constexpr std::string_view kRateSuffix = "_dps";

double medianStepS(const Eigen::VectorXd& timeS) {
    Eigen::VectorXd steps = timeS.tail(timeS.size() - 1) - timeS.head(timeS.size() - 1);
    double* const middle = steps.data() + steps.size() / 2;
    std::nth_element(steps.data(), middle, steps.data() + steps.size());
    return *middle;
}

} // namespace

std::vector<std::string> recordingColumnNames(const Recording& recording) {
    const std::vector<std::string> channels =
        recording.channelNames.empty() ? Recording::defaultChannelNames(recording.gyroCount())
                                       : recording.channelNames;
    std::vector<std::string> names = {"time_s"};
    for (const std::string& channel : channels) {
        std::string name = channel + std::string(kRateSuffix);
        // A gyro named like the time or reference column would not read back as a gyro.
        if (looksLikeTimeColumn(name) || looksLikeReferenceColumn(name)) {
            throw std::invalid_argument("channel header '" + name +
                                        "' would be read back as a time or reference column");
        }
        names.push_back(std::move(name));
    }
    if (recording.referenceDps) {
        names.emplace_back("reference_dps");
    }
    return names;
}

std::string channelNameFromColumn(const std::string& columnName, std::size_t gyroIndex) {
    std::string name = columnName;
    // The unit belongs to the file's column, not to the channel name.
    if (name.size() > kRateSuffix.size() && name.ends_with(kRateSuffix)) {
        name.resize(name.size() - kRateSuffix.size());
    }
    return name.empty() ? "gyro" + std::to_string(gyroIndex + 1) : name;
}

TimingFindings analyseTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz) {
    TimingFindings findings;
    if (timeS.size() < 2) {
        if (!givenFsHz) {
            throw TimingError("at least 2 samples needed to estimate the sample rate (use fs)");
        }
        findings.fsHz = *givenFsHz;
        return findings;
    }
    const double medianS = medianStepS(timeS);
    if (!(medianS > 0.0)) {
        throw TimingError("cannot use the time stamps: their median step is " +
                          shortestNumberText(medianS) + " s");
    }
    if (givenFsHz) {
        if (std::abs(medianS * *givenFsHz - 1.0) > kFsRelativeTolerance) {
            throw TimingError("the time stamps' median step of " + shortestNumberText(medianS) +
                              " s (" + shortestNumberText(1.0 / medianS) +
                              " Hz) disagrees with the sample rate of " +
                              shortestNumberText(*givenFsHz) + " Hz");
        }
        findings.fsHz = *givenFsHz;
    } else {
        findings.fsHz = 1.0 / medianS;
        findings.fsEstimated = true;
    }
    const double periodS = 1.0 / findings.fsHz;
    for (Eigen::Index k = 0; k + 1 < timeS.size(); ++k) {
        const double stepS = timeS[k + 1] - timeS[k];
        if (!(stepS > 0.0)) {
            ++findings.nonMonotonicSteps;
        } else if (stepS > kGapFactor * periodS) {
            ++findings.gaps;
        } else {
            findings.maxJitterS = std::max(findings.maxJitterS, std::abs(stepS - periodS));
        }
    }
    return findings;
}

} // namespace vgyro::io
