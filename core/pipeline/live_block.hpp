#pragma once
// The unit in which live samples travel from a source (serial port, replay) to the live
// filters: a block of consecutive samples, never one sample at a time.

#include "core/io/segment_marker.hpp"

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace vgyro {

// Where a new segment begins inside a block: a board reset, or the first sample after a
// lost port was reopened.
struct LiveSegmentStart {
    Eigen::Index sample = 0; // the new segment's first sample in the block
    // The old segment's last time stamp [s] (NaN when the stream had no sample before).
    double resetAfterS = 0.0;
    SegmentCause cause = SegmentCause::BoardReset;
    double gapS = 0.0; // PortReopened: how long the port was away [s]; 0 for a board reset
    bool operator==(const LiveSegmentStart&) const = default;
};

// Consecutive samples of an array of N gyros, as they arrived.
struct LiveBlock {
    Eigen::VectorXd timeS;                       // K time stamps [s], see the source's time base
    Eigen::MatrixXd ratesDps;                    // N x K gyro rates [deg/s], one column per sample
    std::optional<Eigen::VectorXd> referenceDps; // K reference rates [deg/s] when frames carry one
    // K stream positions: consecutive samples differ by 1 plus the samples the frame
    // counter says were dropped between them (the first sample of a stream is 0).
    std::vector<std::uint64_t> sampleIndex;
    // New segments inside the block, in order: samples from one on do not continue the ones
    // before it (their time and sampleIndex may start again).
    std::vector<LiveSegmentStart> segmentStarts;
    // When the newest bytes of this block were read (for latency displays).
    std::chrono::steady_clock::time_point arrival;

    int gyroCount() const { return static_cast<int>(ratesDps.rows()); }
    Eigen::Index sampleCount() const { return ratesDps.cols(); }
};

} // namespace vgyro
