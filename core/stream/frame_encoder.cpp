#include "core/stream/frame_encoder.hpp"

#include "core/stream/byte_order.hpp"
#include "core/stream/checksum.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vgyro {

namespace {

std::string numberText(double value) {
    char text[32];
    return {text, std::to_chars(text, text + sizeof text, value).ptr};
}

// "gyro 3" or "reference": value number gyroCount + 1 is the reference.
std::string valueName(int valueNumber, int gyroCount) {
    return valueNumber > gyroCount ? "reference" : "gyro " + std::to_string(valueNumber);
}

// The counts a value of deg/s becomes, or a range error saying what would fit.
template <typename Signed>
Signed countsFor(double valueDps, double scale, int valueNumber, int gyroCount) {
    const double counts = std::nearbyint(valueDps / scale);
    constexpr auto lowest = static_cast<double>(std::numeric_limits<Signed>::min());
    constexpr auto highest = static_cast<double>(std::numeric_limits<Signed>::max());
    if (!(counts >= lowest && counts <= highest)) {
        throw std::range_error(
            "frame encoder: " + valueName(valueNumber, gyroCount) + " rate " +
            numberText(valueDps) + " deg/s does not fit " + std::to_string(8 * sizeof(Signed)) +
            "-bit counts at " + numberText(scale) + " deg/s per count (range " +
            numberText(lowest * scale) + " to " + numberText(highest * scale) + " deg/s)");
    }
    return static_cast<Signed>(counts);
}

} // namespace

FrameEncoder::FrameEncoder(FrameFormat format, FrameEncoderOptions options)
    : format_(std::move(format))
    , options_(options) {
    format_.validate();
    if (options_.significantDigits < 0 || options_.significantDigits > 17) {
        throw std::invalid_argument("frame encoder: significant digits " +
                                    std::to_string(options_.significantDigits) +
                                    " is not in 1..17 (or 0 for the shortest exact text)");
    }
}

void FrameEncoder::append(const StreamSample& sample, std::vector<std::uint8_t>& out) const {
    if (sample.ratesDps.size() != static_cast<std::size_t>(format_.gyroCount)) {
        throw std::invalid_argument("frame encoder: sample has " +
                                    std::to_string(sample.ratesDps.size()) + " rates, format has " +
                                    std::to_string(format_.gyroCount) + " gyros");
    }
    const auto requireFinite = [](double value, const std::string& what) {
        if (!std::isfinite(value)) {
            throw std::invalid_argument("frame encoder: " + what + " is not finite");
        }
    };
    for (std::size_t i = 0; i < sample.ratesDps.size(); ++i) {
        requireFinite(sample.ratesDps[i], "rate of gyro " + std::to_string(i + 1));
    }
    requireFinite(sample.timeS, "time");
    requireFinite(sample.referenceDps, "reference");
    if (format_.encoding == FrameEncoding::Ascii) {
        appendAscii(sample, out);
    } else {
        appendBinary(sample, out);
    }
}

void FrameEncoder::appendNumber(double value, std::vector<std::uint8_t>& out) const {
    char text[40];
    const std::to_chars_result result =
        options_.significantDigits == 0
            ? std::to_chars(text, text + sizeof text, value)
            : std::to_chars(text, text + sizeof text, value, std::chars_format::general,
                            options_.significantDigits);
    out.insert(out.end(), text, result.ptr);
}

void FrameEncoder::appendAscii(const StreamSample& sample, std::vector<std::uint8_t>& out) const {
    const auto separator = static_cast<std::uint8_t>(separatorCharacter(format_.separator));
    bool first = true;
    const auto startField = [&] {
        if (!first) {
            out.push_back(separator);
        }
        first = false;
    };
    if (format_.hasCounter) {
        startField();
        const std::uint64_t mask = (std::uint64_t{1} << format_.counterBits) - 1;
        char text[24];
        out.insert(out.end(), text,
                   std::to_chars(text, text + sizeof text, sample.counter & mask).ptr);
    }
    if (format_.hasTime) {
        startField();
        appendNumber(sample.timeS, out);
    }
    for (const double rateDps : sample.ratesDps) {
        startField();
        appendNumber(rateDps / format_.scaleDpsPerUnit, out);
    }
    if (format_.hasReference) {
        startField();
        appendNumber(sample.referenceDps / format_.scaleDpsPerUnit, out);
    }
    out.push_back('\n');
}

void FrameEncoder::storeValue(double valueDps, int valueNumber, std::uint8_t* data) const {
    const double scale = format_.scaleDpsPerUnit;
    switch (format_.sampleType) {
    case SampleType::Int16:
        bytes::store(std::bit_cast<std::uint16_t>(
                         countsFor<std::int16_t>(valueDps, scale, valueNumber, format_.gyroCount)),
                     data, format_.byteOrder);
        break;
    case SampleType::Int32:
        bytes::store(std::bit_cast<std::uint32_t>(
                         countsFor<std::int32_t>(valueDps, scale, valueNumber, format_.gyroCount)),
                     data, format_.byteOrder);
        break;
    case SampleType::Float32: {
        const auto value = static_cast<float>(valueDps / scale);
        if (!std::isfinite(value)) {
            throw std::range_error("frame encoder: " + valueName(valueNumber, format_.gyroCount) +
                                   " rate " + numberText(valueDps) +
                                   " deg/s overflows float32 at " + numberText(scale) +
                                   " deg/s per unit");
        }
        bytes::store(std::bit_cast<std::uint32_t>(value), data, format_.byteOrder);
        break;
    }
    }
}

void FrameEncoder::appendBinary(const StreamSample& sample, std::vector<std::uint8_t>& out) const {
    const std::size_t start = out.size();
    out.resize(start + format_.binaryFrameBytes());
    std::uint8_t* data = out.data() + start;
    const auto syncLength = static_cast<std::size_t>(format_.syncLength);
    std::copy_n(format_.syncBytes.begin(), syncLength, data);
    std::uint8_t* field = data + syncLength;
    if (format_.hasCounter) {
        switch (format_.counterBits) {
        case 8:
            field[0] = static_cast<std::uint8_t>(sample.counter);
            break;
        case 16:
            bytes::store(static_cast<std::uint16_t>(sample.counter), field, format_.byteOrder);
            break;
        default:
            bytes::store(static_cast<std::uint32_t>(sample.counter), field, format_.byteOrder);
            break;
        }
        field += format_.counterBits / 8;
    }
    const std::size_t valueBytes = format_.binaryValueBytes();
    int valueNumber = 1;
    for (const double rateDps : sample.ratesDps) {
        storeValue(rateDps, valueNumber++, field);
        field += valueBytes;
    }
    if (format_.hasReference) {
        storeValue(sample.referenceDps, valueNumber, field);
        field += valueBytes;
    }
    const auto payload = std::span<const std::uint8_t>(data + syncLength, field);
    const std::uint32_t checksum = computeChecksum(format_.checksum, payload);
    if (format_.checksumBytes() == 1) {
        field[0] = static_cast<std::uint8_t>(checksum);
    } else if (format_.checksumBytes() == 2) {
        bytes::store(static_cast<std::uint16_t>(checksum), field, format_.byteOrder);
    }
}

} // namespace vgyro
