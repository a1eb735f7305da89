#include "core/model/recording.hpp"

#include <cmath>
#include <stdexcept>

namespace vgyro {

std::optional<std::string> gyroCountProblem(std::size_t gyroCount) {
    if (gyroCount < 2) {
        return "a recording needs at least 2 gyro channels, got " + std::to_string(gyroCount);
    }
    if (gyroCount > static_cast<std::size_t>(kMaxGyroChannels)) {
        return "at most " + std::to_string(kMaxGyroChannels) + " gyro channels, got " +
               std::to_string(gyroCount);
    }
    return std::nullopt;
}

void Recording::validate() const {
    if (const auto problem = gyroCountProblem(static_cast<std::size_t>(ratesDps.rows()))) {
        throw std::invalid_argument(*problem);
    }
    if (!(fsHz > 0.0) || !std::isfinite(fsHz)) {
        throw std::invalid_argument("sample rate fs must be > 0 Hz");
    }
    if (timeS.size() != sampleCount()) {
        throw std::invalid_argument("recording has " + std::to_string(timeS.size()) +
                                    " time stamps for " + std::to_string(sampleCount()) +
                                    " samples");
    }
    if (referenceDps && referenceDps->size() != sampleCount()) {
        throw std::invalid_argument("reference has " + std::to_string(referenceDps->size()) +
                                    " samples, gyros have " + std::to_string(sampleCount()));
    }
    if (!channelNames.empty() && static_cast<int>(channelNames.size()) != gyroCount()) {
        throw std::invalid_argument("recording has " + std::to_string(channelNames.size()) +
                                    " channel names for " + std::to_string(gyroCount()) +
                                    " channels");
    }
    // One vectorised pass over the samples in the usual case (a maximum, not a test per
    // value): NaN propagates into the maximum and fails the comparison, infinity exceeds the
    // bound; only a failure looks again to say which.
    const auto withinBound = [](const auto& values) {
        return values.size() == 0 ||
               values.array().abs().template maxCoeff<Eigen::PropagateNaN>() <= kMaxValueMagnitude;
    };
    if (withinBound(ratesDps) && timeS.maxAbsS() <= kMaxValueMagnitude &&
        (!referenceDps || withinBound(*referenceDps))) {
        return;
    }
    if (!ratesDps.allFinite() || !timeS.allFinite() ||
        (referenceDps && !referenceDps->allFinite())) {
        throw std::invalid_argument("recording contains NaN or infinite values");
    }
    throw std::invalid_argument("recording has a value beyond +-1e100 (its statistics "
                                "would overflow)");
}

std::string Recording::channelLabel(int channel) const {
    return channelNames.empty() ? "gyro " + std::to_string(channel + 1)
                                : channelNames[static_cast<std::size_t>(channel)];
}

TimeAxis Recording::uniformTimeS(Eigen::Index sampleCount, double fsHz) {
    return TimeAxis::uniform(sampleCount, fsHz);
}

std::vector<std::string> Recording::defaultChannelNames(int gyroCount) {
    std::vector<std::string> names;
    names.reserve(static_cast<std::size_t>(gyroCount));
    for (int i = 0; i < gyroCount; ++i) {
        names.push_back("gyro" + std::to_string(i + 1));
    }
    return names;
}

} // namespace vgyro
