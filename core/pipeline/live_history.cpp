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
    Eigen::Index first = 0;
    for (const LiveSegmentStart& start : block.segmentStarts) {
        if (start.sample < first || start.sample > block.sampleCount()) {
            throw std::invalid_argument("a segment start at sample " +
                                        std::to_string(start.sample) + " of a block of " +
                                        std::to_string(block.sampleCount()));
        }
        appendSamples(block, first, start.sample - first);
        startSegment(start.resetAfterS);
        first = start.sample;
    }
    appendSamples(block, first, block.sampleCount() - first);
    trim();
}

void LiveHistory::appendSamples(const LiveBlock& block, Eigen::Index first, Eigen::Index count) {
    timeS_.insert(timeS_.end(), block.timeS.data() + first, block.timeS.data() + first + count);
    const double* rates = block.ratesDps.data() + first * gyroCount_;
    ratesDps_.insert(ratesDps_.end(), rates, rates + count * gyroCount_);
    if (hasReference_) {
        if (block.referenceDps) {
            const double* reference = block.referenceDps->data() + first;
            referenceDps_.insert(referenceDps_.end(), reference, reference + count);
        } else {
            referenceDps_.insert(referenceDps_.end(), static_cast<std::size_t>(count),
                                 std::nan(""));
        }
    }
}

void LiveHistory::startSegment(double resetAfterS) {
    previousSegmentEndS_ = resetAfterS;
    ++segment_;
    dropped_ += timeS_.size();
    timeS_.clear();
    ratesDps_.clear();
    referenceDps_.clear();
    clearEstimates();
}

void LiveHistory::appendEstimates(const Eigen::VectorXd& directDps,
                                  const Eigen::VectorXd& differencingDps,
                                  const AdaptiveSeries* adaptive) {
    const auto append = [](auto& to, const auto& values) {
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
    const auto erase = [](auto& v, std::size_t n) {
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
    const auto series = [&]<typename Scalar>(const std::vector<Scalar>& values) {
        using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
        return std::make_shared<const Vector>(
            Eigen::Map<const Vector>(values.data() + first, count));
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
