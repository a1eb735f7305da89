#include "core/stream/frame_parser.hpp"

#include "core/stream/byte_order.hpp"
#include "core/stream/checksum.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace vgyro {

namespace {

bool isLineBreak(std::uint8_t byte) {
    return byte == '\n' || byte == '\r';
}

// A field's text in a message, shortened so that garbage cannot flood the status line.
std::string fieldPreview(std::string_view field) {
    constexpr std::size_t kMaxPreview = 24;
    if (field.size() <= kMaxPreview) {
        return "'" + std::string(field) + "'";
    }
    return "'" + std::string(field.substr(0, kMaxPreview)) + "...'";
}

std::string_view trimBlanks(std::string_view text, bool tabIsBlank) {
    const auto blank = [tabIsBlank](char c) { return c == ' ' || (tabIsBlank && c == '\t'); };
    while (!text.empty() && blank(text.front())) {
        text.remove_prefix(1);
    }
    while (!text.empty() && blank(text.back())) {
        text.remove_suffix(1);
    }
    return text;
}

// Splits a line into at most maxFields + 1 fields (one more than wanted tells "too many").
class FieldSplitter {
public:
    FieldSplitter(std::string_view line, FieldSeparator separator)
        : rest_(line)
        , separator_(separator) {
        if (separator_ == FieldSeparator::Space) {
            rest_ = trimBlanks(rest_, true);
        }
        done_ = rest_.empty() && separator_ == FieldSeparator::Space;
    }

    bool next(std::string_view& field) {
        if (done_) {
            return false;
        }
        std::size_t end = 0;
        if (separator_ == FieldSeparator::Space) {
            end = rest_.find_first_of(" \t");
        } else {
            end = rest_.find(separatorCharacter(separator_));
        }
        if (end == std::string_view::npos) {
            field = trimBlanks(rest_, separator_ != FieldSeparator::Tab);
            done_ = true;
            return true;
        }
        field = trimBlanks(rest_.substr(0, end), separator_ != FieldSeparator::Tab);
        rest_.remove_prefix(end + 1);
        if (separator_ == FieldSeparator::Space) {
            rest_ = trimBlanks(rest_, true);
        }
        return true;
    }

private:
    std::string_view rest_;
    FieldSeparator separator_;
    bool done_ = false;
};

// std::from_chars does not take a leading '+', which device firmware often prints.
std::string_view withoutPlus(std::string_view field) {
    if (field.size() > 1 && field.front() == '+' && field[1] != '-') {
        field.remove_prefix(1);
    }
    return field;
}

bool parseNumber(std::string_view field, double& value) {
    field = withoutPlus(field);
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    return error == std::errc{} && end == field.data() + field.size() && !field.empty();
}

bool parseCounter(std::string_view field, std::uint64_t& value) {
    field = withoutPlus(field);
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    return error == std::errc{} && end == field.data() + field.size() && !field.empty();
}

std::uint64_t counterModulus(int bits) {
    return std::uint64_t{1} << bits;
}

template <SampleType Type, ByteOrder Order>
void decodeValues(const std::uint8_t* data, std::size_t count, double scale, double* out) {
    for (std::size_t i = 0; i < count; ++i) {
        if constexpr (Type == SampleType::Int16) {
            const auto raw = bytes::load<std::uint16_t>(data + 2 * i, Order);
            out[i] = static_cast<double>(static_cast<std::int16_t>(raw)) * scale;
        } else if constexpr (Type == SampleType::Int32) {
            const auto raw = bytes::load<std::uint32_t>(data + 4 * i, Order);
            out[i] = static_cast<double>(static_cast<std::int32_t>(raw)) * scale;
        } else {
            const auto raw = bytes::load<std::uint32_t>(data + 4 * i, Order);
            out[i] = static_cast<double>(std::bit_cast<float>(raw)) * scale;
        }
    }
}

template <SampleType Type>
void decodeValues(ByteOrder order, const std::uint8_t* data, std::size_t count, double scale,
                  double* out) {
    if (order == ByteOrder::Little) {
        decodeValues<Type, ByteOrder::Little>(data, count, scale, out);
    } else {
        decodeValues<Type, ByteOrder::Big>(data, count, scale, out);
    }
}

void decodeValues(SampleType type, ByteOrder order, const std::uint8_t* data, std::size_t count,
                  double scale, double* out) {
    switch (type) {
    case SampleType::Int16:
        decodeValues<SampleType::Int16>(order, data, count, scale, out);
        break;
    case SampleType::Int32:
        decodeValues<SampleType::Int32>(order, data, count, scale, out);
        break;
    case SampleType::Float32:
        decodeValues<SampleType::Float32>(order, data, count, scale, out);
        break;
    }
}

} // namespace

FrameParser::FrameParser(FrameFormat format, FrameParserOptions options)
    : format_(std::move(format))
    , maxLineBytes_(0) {
    format_.validate();
    maxLineBytes_ =
        options.maxLineBytes != 0 ? options.maxLineBytes : format_.defaultMaxLineBytes();
    if (format_.encoding == FrameEncoding::Binary) {
        frameBytes_ = format_.binaryFrameBytes();
    }
    fieldValues_.resize(static_cast<std::size_t>(format_.gyroCount) + 1);
}

void FrameParser::feed(std::string_view bytes, SampleBlock& block) {
    feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), block);
}

void FrameParser::feed(std::span<const std::uint8_t> bytes, SampleBlock& block) {
    if (!block.empty() && block.gyroCount != format_.gyroCount) {
        throw std::invalid_argument("frame parser: the block holds samples of " +
                                    std::to_string(block.gyroCount) + " gyros, the format has " +
                                    std::to_string(format_.gyroCount));
    }
    block.gyroCount = format_.gyroCount;
    stats_.bytesIn += bytes.size();
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
    const std::size_t consumed = format_.encoding == FrameEncoding::Ascii
                                     ? parseAsciiLines(block, false)
                                     : parseBinaryFrames(block);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(consumed));
    bufferOffset_ += consumed;
}

void FrameParser::finish(SampleBlock& block) {
    block.gyroCount = format_.gyroCount;
    std::size_t consumed = 0;
    if (format_.encoding == FrameEncoding::Ascii) {
        consumed = parseAsciiLines(block, true);
    }
    if (consumed < buffer_.size()) {
        noteProblem(bufferOffset_ + consumed, "stream ends inside a frame");
        stats_.resyncBytesSkipped += buffer_.size() - consumed;
    }
    bufferOffset_ += buffer_.size();
    buffer_.clear();
    discardingLine_ = false;
}

void FrameParser::dropIncompleteFrame() {
    if (!buffer_.empty()) {
        noteProblem(bufferOffset_, "the stream broke off inside a frame (dropped)");
        stats_.resyncBytesSkipped += buffer_.size();
        bufferOffset_ += buffer_.size();
        buffer_.clear();
    }
    discardingLine_ = false;
}

void FrameParser::breakOff() {
    dropIncompleteFrame();
    haveLastCounter_ = false;
    haveLastTime_ = false;
    nextSampleIndex_ = 0;
}

void FrameParser::reset() {
    stats_ = {};
    lastProblem_.clear();
    buffer_.clear();
    bufferOffset_ = 0;
    discardingLine_ = false;
    haveLastCounter_ = false;
    lastCounter_ = 0;
    haveLastTime_ = false;
    lastTimeS_ = 0.0;
    nextSampleIndex_ = 0;
}

void FrameParser::noteProblem(std::uint64_t offset, std::string_view what) {
    lastProblem_ = "byte " + std::to_string(offset) + ": ";
    lastProblem_ += what;
}

std::size_t FrameParser::parseAsciiLines(SampleBlock& block, bool endOfStream) {
    const std::uint8_t* data = buffer_.data();
    const std::size_t size = buffer_.size();
    std::size_t pos = 0;
    while (pos < size) {
        const std::uint8_t* lineEnd = std::find_if(data + pos, data + size, isLineBreak);
        const auto end = static_cast<std::size_t>(lineEnd - data);
        const std::size_t length = end - pos;
        if (discardingLine_) {
            stats_.resyncBytesSkipped += length;
            pos = end;
            if (end < size) {
                discardingLine_ = false;
                ++pos;
            }
            continue;
        }
        if (length > maxLineBytes_) {
            ++stats_.overlongLines;
            stats_.resyncBytesSkipped += length;
            noteProblem(bufferOffset_ + pos, "line longer than " + std::to_string(maxLineBytes_) +
                                                 " bytes without a line break");
            discardingLine_ = end == size;
            pos = end == size ? end : end + 1;
            continue;
        }
        if (end == size && !endOfStream) {
            break; // the rest of the line is still to come
        }
        const std::string_view line(reinterpret_cast<const char*>(data + pos), length);
        if (!trimBlanks(line, true).empty()) {
            if (parseAsciiLine(line, bufferOffset_ + pos, block)) {
                ++stats_.framesOk;
            } else {
                ++stats_.badFrames;
            }
        }
        pos = end == size ? end : end + 1;
    }
    return pos;
}

bool FrameParser::parseAsciiLine(std::string_view line, std::uint64_t lineOffset,
                                 SampleBlock& block) {
    const int expectedFields = format_.asciiFieldCount();
    FieldSplitter splitter(line, format_.separator);
    std::string_view field;
    std::uint64_t counter = 0;
    double timeS = 0.0;
    double referenceDps = 0.0;
    int fieldCount = 0;
    const auto fieldOffset = [&] {
        return lineOffset + static_cast<std::uint64_t>(field.data() - line.data());
    };
    while (splitter.next(field)) {
        ++fieldCount;
        if (fieldCount > expectedFields) {
            break;
        }
        const int index = fieldCount - 1;
        if (format_.hasCounter && index == 0) {
            if (!parseCounter(field, counter) || counter >= counterModulus(format_.counterBits)) {
                noteProblem(fieldOffset(),
                            "counter field " + fieldPreview(field) +
                                " is not a whole number from 0 to " +
                                std::to_string(counterModulus(format_.counterBits) - 1));
                return false;
            }
            continue;
        }
        double value = 0.0;
        if (!parseNumber(field, value)) {
            noteProblem(fieldOffset(), "field " + std::to_string(fieldCount) + " " +
                                           fieldPreview(field) + " is not a number");
            return false;
        }
        const int timeIndex = format_.hasCounter ? 1 : 0;
        const bool isTime = format_.hasTime && index == timeIndex;
        if (!isTime) {
            value *= format_.scaleDpsPerUnit;
        }
        if (!std::isfinite(value)) {
            noteProblem(fieldOffset(), "field " + std::to_string(fieldCount) + " " +
                                           fieldPreview(field) + " is not finite");
            return false;
        }
        const int gyroIndex = index - timeIndex - (format_.hasTime ? 1 : 0);
        if (isTime) {
            timeS = value;
        } else if (gyroIndex < format_.gyroCount) {
            fieldValues_[static_cast<std::size_t>(gyroIndex)] = value;
        } else {
            referenceDps = value;
        }
    }
    if (fieldCount != expectedFields) {
        const std::string found = fieldCount > expectedFields
                                      ? "more than " + std::to_string(expectedFields)
                                      : std::to_string(fieldCount);
        noteProblem(lineOffset,
                    "line has " + found + " fields, expected " + std::to_string(expectedFields));
        return false;
    }
    acceptSample(fieldValues_.data(), static_cast<std::uint32_t>(counter), timeS, referenceDps,
                 block);
    return true;
}

std::size_t FrameParser::parseBinaryFrames(SampleBlock& block) {
    const std::uint8_t* data = buffer_.data();
    const std::size_t size = buffer_.size();
    const auto syncLength = static_cast<std::size_t>(format_.syncLength);
    const std::uint8_t* sync = format_.syncBytes.data();
    std::size_t pos = 0;
    std::size_t afterFailedFrame = size + 1;
    while (size - pos >= syncLength) {
        if (std::memcmp(data + pos, sync, syncLength) != 0) {
            // Skip to the next candidate first sync byte.
            const void* found = std::memchr(data + pos + 1, sync[0], size - pos - 1);
            const std::size_t next =
                found == nullptr
                    ? size
                    : static_cast<std::size_t>(static_cast<const std::uint8_t*>(found) - data);
            if (pos != afterFailedFrame) { // keep the checksum message of the failed frame
                noteProblem(bufferOffset_ + pos,
                            std::to_string(next - pos) + " bytes without sync skipped");
            }
            stats_.resyncBytesSkipped += next - pos;
            pos = next;
            continue;
        }
        if (size - pos < frameBytes_) {
            break; // the rest of the frame is still to come
        }
        const std::uint8_t* frame = data + pos;
        if (format_.checksum != Checksum::None) {
            const std::size_t checksumBytes = format_.checksumBytes();
            const std::size_t payloadBytes = frameBytes_ - syncLength - checksumBytes;
            const std::uint32_t computed =
                computeChecksum(format_.checksum, std::span(frame + syncLength, payloadBytes));
            const std::uint8_t* stored = frame + syncLength + payloadBytes;
            const std::uint32_t expected =
                checksumBytes == 1 ? stored[0]
                                   : bytes::load<std::uint16_t>(stored, format_.byteOrder);
            if (computed != expected) {
                ++stats_.checksumFailures;
                noteProblem(bufferOffset_ + pos, "checksum mismatch");
                // The sync may have been payload: look for the next one inside this frame.
                ++stats_.resyncBytesSkipped;
                ++pos;
                afterFailedFrame = pos;
                continue;
            }
        }
        if (decodeBinaryFrame(frame, bufferOffset_ + pos, block)) {
            ++stats_.framesOk;
        } else {
            ++stats_.badFrames;
        }
        pos += frameBytes_;
    }
    return pos;
}

bool FrameParser::decodeBinaryFrame(const std::uint8_t* frame, std::uint64_t frameOffset,
                                    SampleBlock& block) {
    const std::uint8_t* field = frame + format_.syncLength;
    std::uint32_t counter = 0;
    if (format_.hasCounter) {
        switch (format_.counterBits) {
        case 8:
            counter = field[0];
            break;
        case 16:
            counter = bytes::load<std::uint16_t>(field, format_.byteOrder);
            break;
        default:
            counter = bytes::load<std::uint32_t>(field, format_.byteOrder);
            break;
        }
        field += format_.counterBits / 8;
    }
    const std::size_t valueCount =
        static_cast<std::size_t>(format_.gyroCount) + (format_.hasReference ? 1 : 0);
    double* values = fieldValues_.data();
    decodeValues(format_.sampleType, format_.byteOrder, field, valueCount, format_.scaleDpsPerUnit,
                 values);
    if (format_.sampleType == SampleType::Float32) {
        for (std::size_t i = 0; i < valueCount; ++i) {
            if (!std::isfinite(values[i])) {
                noteProblem(frameOffset,
                            "value " + std::to_string(i + 1) + " of the frame is not finite");
                return false;
            }
        }
    }
    acceptSample(values, counter, 0.0, format_.hasReference ? values[format_.gyroCount] : 0.0,
                 block);
    return true;
}

bool FrameParser::counterSaysReset(std::uint32_t counter, std::uint64_t gap) const {
    const std::uint64_t modulus = counterModulus(format_.counterBits);
    if (gap >= modulus / 2) { // backwards: by more than a repeat, or to 0
        const std::uint64_t back = (std::uint64_t{lastCounter_} - counter) & (modulus - 1);
        return back > kRepeatSpan || counter == 0;
    }
    // Forward to 0 by more than a few lost frames: with no time field to tell, a restart
    // (a wrap, with or without losses, ends just before 0).
    return !format_.hasTime && counter == 0 && gap > kRepeatSpan;
}

void FrameParser::acceptSample(const double* ratesDps, std::uint32_t counter, double timeS,
                               double referenceDps, SampleBlock& block) {
    std::uint64_t index = nextSampleIndex_;
    bool reset = format_.hasTime && haveLastTime_ && timeS < lastTimeS_;
    std::uint64_t gap = 0;
    if (format_.hasCounter && haveLastCounter_) {
        const std::uint64_t modulus = counterModulus(format_.counterBits);
        gap = (std::uint64_t{counter} - lastCounter_ - 1) & (modulus - 1);
        if (gap >= modulus / 2) {
            ++stats_.counterRestarts;
        }
        reset = reset || counterSaysReset(counter, gap);
    }
    if (reset) {
        ++stats_.boardResets;
        block.segmentStarts.push_back(block.sampleIndex.size());
        index = 0;
    } else if (format_.hasCounter && haveLastCounter_ &&
               gap < counterModulus(format_.counterBits) / 2) {
        stats_.droppedSamples += gap;
        index += gap;
    }
    if (format_.hasCounter) {
        haveLastCounter_ = true;
        lastCounter_ = counter;
        block.counters.push_back(counter);
    }
    nextSampleIndex_ = index + 1;
    block.sampleIndex.push_back(index);
    block.ratesDpsValues.insert(block.ratesDpsValues.end(), ratesDps, ratesDps + format_.gyroCount);
    if (format_.hasTime) {
        haveLastTime_ = true;
        lastTimeS_ = timeS;
        block.deviceTimeS.push_back(timeS);
    }
    if (format_.hasReference) {
        block.referenceDps.push_back(referenceDps);
    }
}

} // namespace vgyro
