#pragma once
// A block of parsed stream samples: N gyro rates per sample plus what the frames carried.
// The rates are stored like Recording::ratesDps (N x K column-major, one column per
// sample). The vectors keep their capacity across clear(), so a block reused for every
// feed() allocates nothing once it has grown to the usual block size.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vgyro {

struct SampleBlock {
    int gyroCount = 0;
    std::vector<double> ratesDpsValues; // N * K rates [deg/s], sample after sample
    // K stream positions: the first sample is 0, each further sample adds 1 plus the samples
    // the counter field says were dropped before it (so index / fs is a time axis with gaps).
    std::vector<std::uint64_t> sampleIndex;
    std::vector<std::uint32_t> counters; // K raw counter fields, empty without a counter
    std::vector<double> deviceTimeS;     // K device time stamps [s], empty without time
    std::vector<double> referenceDps;    // K reference rates [deg/s], empty without one
    // Positions (0 .. K-1) of the samples that begin a new segment: the board reset (its
    // counter or time went back), so these samples do not continue the ones before them.
    // Their sampleIndex starts again at 0. Empty for a stream without resets.
    std::vector<std::size_t> segmentStarts;

    Eigen::Index sampleCount() const { return static_cast<Eigen::Index>(sampleIndex.size()); }
    bool empty() const { return sampleIndex.empty(); }
    // N x K view of ratesDpsValues; valid until the block changes.
    Eigen::Map<const Eigen::MatrixXd> ratesDps() const {
        return {ratesDpsValues.data(), gyroCount, sampleCount()};
    }
    // Removes the samples, keeps the capacity.
    void clear() {
        ratesDpsValues.clear();
        sampleIndex.clear();
        counters.clear();
        deviceTimeS.clear();
        referenceDps.clear();
        segmentStarts.clear();
    }
};

} // namespace vgyro
