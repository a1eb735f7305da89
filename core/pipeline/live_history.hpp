#pragma once
// The samples of a live stream kept for the filters, the frames and re-filtering, with the
// models' estimates where the filters have run.

#include "core/model/recording.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "core/pipeline/live_block.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vgyro {

// The samples kept, oldest first (up to a cap), with the models' estimates where the
// filters have run (the adaptive model's when it runs). Only the newest segment is kept: a
// board reset in a block (LiveBlock::segmentStarts) empties the history, so samples of two
// segments never meet in the filters, frames or statistics. Not thread-safe:
// LiveComputation guards it.
class LiveHistory {
public:
    explicit LiveHistory(Eigen::Index maxSamples);
    void append(const LiveBlock& block);
    // The segment the samples belong to: 1 until the first board reset.
    int segment() const { return segment_; }
    // The last time stamp [s] of the segment before this one (NaN in segment 1 or when that
    // segment had no sample).
    double previousSegmentEndS() const { return previousSegmentEndS_; }
    // Appends the estimates of the samples from index filtered() on; the adaptive model's
    // with every block or with none since clearEstimates().
    void appendEstimates(const Eigen::VectorXd& directDps, const Eigen::VectorXd& differencingDps,
                         const AdaptiveSeries* adaptive);
    void clearEstimates();
    Eigen::Index size() const { return static_cast<Eigen::Index>(timeS_.size()); }
    Eigen::Index filtered() const { return static_cast<Eigen::Index>(directDps_.size()); }
    int gyroCount() const { return gyroCount_; }
    bool hasReference() const { return hasReference_; }
    // Samples first .. first + count - 1 as a recording (N x K rates), for the filters.
    Recording recording(Eigen::Index first, Eigen::Index count, double fsHz) const;
    // The last samples within windowS of the newest, with their estimates.
    FusionResultPtr tail(double windowS, double fsHz) const;
    std::uint64_t droppedFromFront() const { return dropped_; }

private:
    void appendSamples(const LiveBlock& block, Eigen::Index first, Eigen::Index count);
    void startSegment(double resetAfterS);
    void trim();

    Eigen::Index maxSamples_;
    int gyroCount_ = 0;
    bool hasReference_ = false;
    std::vector<double> timeS_;
    std::vector<double> ratesDps_; // N per sample, sample-major
    std::vector<double> referenceDps_;
    std::vector<double> directDps_;
    std::vector<double> differencingDps_;
    std::vector<double> adaptiveDps_;
    std::vector<float> adaptiveQOmegaDegH_; // float32, see AdaptiveDirectFilter::process
    std::uint64_t dropped_ = 0;
    int segment_ = 1;
    double previousSegmentEndS_ = std::nan("");
};

} // namespace vgyro
