#include "core/pipeline/live_history.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vgyro {

LiveHistory::LiveHistory(Eigen::Index maxSamples)
    : maxSamples_(maxSamples) {}

void LiveHistory::append(const LiveBlock& block) {
    if (gyroCount_ == 0) {
        gyroCount_ = block.gyroCount();
        hasReference_ = block.referenceDps.has_value();
    }
    if (block.gyroCount() != gyroCount_) {
        throw std::invalid_argument("a block of " + std::to_string(block.gyroCount()) +
                                    " gyros in a stream of " + std::to_string(gyroCount_));
    }
    const Eigen::Index k = block.sampleCount();
    timeS_.insert(timeS_.end(), block.timeS.data(), block.timeS.data() + k);
    ratesDps_.insert(ratesDps_.end(), block.ratesDps.data(),
                     block.ratesDps.data() + k * gyroCount_);
    if (hasReference_) {
        const Eigen::VectorXd none = Eigen::VectorXd::Constant(k, std::nan(""));
        const Eigen::VectorXd& reference = block.referenceDps ? *block.referenceDps : none;
        referenceDps_.insert(referenceDps_.end(), reference.data(), reference.data() + k);
    }
    trim();
}

void LiveHistory::appendEstimates(const Eigen::VectorXd& directDps,
                                  const Eigen::VectorXd& differencingDps,
                                  const AdaptiveSeries* adaptive) {
    const auto append = [](std::vector<double>& to, const Eigen::VectorXd& values) {
        to.insert(to.end(), values.data(), values.data() + values.size());
    };
    append(directDps_, directDps);
    append(differencingDps_, differencingDps);
    if (adaptive) {
        append(adaptiveDps_, adaptive->estimateDps);
        append(adaptiveQOmegaDegH_, adaptive->qOmegaDegH);
    }
}

void LiveHistory::clearEstimates() {
    directDps_.clear();
    differencingDps_.clear();
    adaptiveDps_.clear();
    adaptiveQOmegaDegH_.clear();
}

void LiveHistory::trim() {
    if (size() <= maxSamples_) {
        return;
    }
    // Drop the oldest half at once: amortised O(1) per sample.
    const auto drop = static_cast<std::size_t>(size() - maxSamples_ / 2);
    const auto erase = [](std::vector<double>& v, std::size_t n) {
        v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(n, v.size())));
    };
    erase(timeS_, drop);
    erase(ratesDps_, drop * static_cast<std::size_t>(gyroCount_));
    erase(referenceDps_, hasReference_ ? drop : 0);
    erase(directDps_, drop);
    erase(differencingDps_, drop);
    erase(adaptiveDps_, drop);
    erase(adaptiveQOmegaDegH_, drop);
    dropped_ += drop;
}

Recording LiveHistory::recording(Eigen::Index first, Eigen::Index count, double fsHz) const {
    Recording r;
    r.fsHz = fsHz;
    r.timeS = Eigen::Map<const Eigen::VectorXd>(timeS_.data() + first, count);
    r.ratesDps =
        Eigen::Map<const Eigen::MatrixXd>(ratesDps_.data() + first * gyroCount_, gyroCount_, count);
    if (hasReference_) {
        r.referenceDps = Eigen::Map<const Eigen::VectorXd>(referenceDps_.data() + first, count);
    }
    r.channelNames = Recording::defaultChannelNames(gyroCount_);
    r.provenance = "live stream";
    return r;
}

FusionResultPtr LiveHistory::tail(double windowS, double fsHz) const {
    const Eigen::Index end = filtered();
    if (end < 2) {
        return nullptr;
    }
    const double newest = timeS_[static_cast<std::size_t>(end - 1)];
    const auto firstIt = std::lower_bound(timeS_.begin(), timeS_.begin() + end, newest - windowS);
    const Eigen::Index first = std::min<Eigen::Index>(firstIt - timeS_.begin(), end - 2);
    const Eigen::Index count = end - first;
    auto result = std::make_shared<FusionResult>();
    result->request.recording = std::make_shared<const Recording>(recording(first, count, fsHz));
    const auto series = [&](const std::vector<double>& values) {
        return std::make_shared<const Eigen::VectorXd>(
            Eigen::Map<const Eigen::VectorXd>(values.data() + first, count));
    };
    result->directDps = series(directDps_);
    result->differencingDps = series(differencingDps_);
    if (adaptiveDps_.size() == directDps_.size()) { // the adaptive model ran on every sample
        result->adaptiveDps = series(adaptiveDps_);
        result->adaptiveQOmegaDegH = series(adaptiveQOmegaDegH_);
    }
    return result;
}

} // namespace vgyro
