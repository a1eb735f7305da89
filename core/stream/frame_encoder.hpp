#pragma once
// Samples -> bytes in a FrameFormat: the simulated array board of `vgyro-cli stream` and
// the counterpart of FrameParser.

#include "core/stream/frame_format.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace vgyro {

struct StreamSample {
    std::span<const double> ratesDps; // N gyro rates [deg/s]
    std::uint64_t counter = 0;        // written modulo 2^counterBits
    double timeS = 0.0;               // device time [s] (ASCII with time only)
    double referenceDps = 0.0;        // reference rate [deg/s] (formats with a reference)
};

struct FrameEncoderOptions {
    // ASCII: significant digits of the numbers (1..17); 0 = shortest text that reads back
    // as the same double.
    int significantDigits = 0;
};

class FrameEncoder {
public:
    // Throws FrameFormatError when the format is not valid, std::invalid_argument when the
    // digits are out of range.
    explicit FrameEncoder(FrameFormat format, FrameEncoderOptions options = {});

    // Appends one frame to out. Throws std::invalid_argument when the sample has the wrong
    // gyro count or a value is not finite, std::range_error naming the value when it does
    // not fit the binary sample type at the format's scale (a real board would clip; a
    // silently clipped simulation would be a wrong result).
    void append(const StreamSample& sample, std::vector<std::uint8_t>& out) const;

    const FrameFormat& format() const { return format_; }

private:
    void appendAscii(const StreamSample& sample, std::vector<std::uint8_t>& out) const;
    void appendBinary(const StreamSample& sample, std::vector<std::uint8_t>& out) const;
    void appendNumber(double value, std::vector<std::uint8_t>& out) const;
    void storeValue(double valueDps, int valueNumber, std::uint8_t* data) const;

    FrameFormat format_;
    FrameEncoderOptions options_;
};

} // namespace vgyro
