#include "core/stream/capture_reader.hpp"

#include "core/io/recording_columns.hpp"
#include "core/io/text_format.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace vgyro {
namespace {

// The samples of a capture in the Recording's layout, appended feed by feed: the file's
// samples are held once (a SampleBlock of the whole file and then a Recording copied from
// it held them twice: 7.8 GB for 8 h of 16 gyros at 1 kHz). A binary frame has a fixed size,
// so the file size bounds the samples and the storage is allocated once; ASCII lines vary,
// so it grows by doubling. Storage past the samples is never written (no resident memory)
// and is trimmed at the end.
class CaptureSamples {
public:
    CaptureSamples(const FrameFormat& format, std::size_t fileBytes)
        : format_(format) {
        const Eigen::Index capacity =
            format.encoding == FrameEncoding::Binary
                ? static_cast<Eigen::Index>(fileBytes / format.binaryFrameBytes())
                : kFirstAsciiCapacity;
        reserve(capacity);
    }

    void append(const SampleBlock& block) {
        const Eigen::Index added = block.sampleCount();
        if (count_ + added > ratesDps_.cols()) {
            reserve(std::max(2 * ratesDps_.cols(), count_ + added));
        }
        ratesDps_.middleCols(count_, added) = block.ratesDps();
        for (Eigen::Index k = 0; k < added; ++k) {
            const auto i = static_cast<std::size_t>(k);
            // The sample index until the time axis is known (exact in a double up to 2^53).
            timeOrIndex_(count_ + k) =
                format_.hasTime ? block.deviceTimeS[i] : static_cast<double>(block.sampleIndex[i]);
            if (format_.hasReference) {
                referenceDps_(count_ + k) = block.referenceDps[i];
            }
        }
        count_ += added;
    }

    Eigen::Index count() const { return count_; }

    // Moves the samples into the recording; without device time the time axis is
    // sample index / fs.
    void moveInto(Recording& recording, const std::string& path, std::optional<double> fsHz) {
        if (!format_.hasTime && !fsHz) {
            throw CaptureError(path, "the frames carry no time stamps: give the sample rate (fs)");
        }
        // Same rows, fewer columns: Eigen shrinks with realloc, which keeps the data in place.
        ratesDps_.conservativeResize(Eigen::NoChange, count_);
        timeOrIndex_.conservativeResize(count_);
        if (!format_.hasTime) {
            for (Eigen::Index k = 0; k < count_; ++k) {
                timeOrIndex_(k) /= *fsHz;
            }
        }
        recording.ratesDps = std::move(ratesDps_);
        recording.timeS = std::move(timeOrIndex_);
        if (format_.hasReference) {
            referenceDps_.conservativeResize(count_);
            recording.referenceDps = std::move(referenceDps_);
        }
    }

private:
    static constexpr Eigen::Index kFirstAsciiCapacity = 1 << 16;

    void reserve(Eigen::Index capacity) {
        ratesDps_.conservativeResize(format_.gyroCount, capacity);
        timeOrIndex_.conservativeResize(capacity);
        if (format_.hasReference) {
            referenceDps_.conservativeResize(capacity);
        }
    }

    const FrameFormat& format_;
    Eigen::MatrixXd ratesDps_;
    Eigen::VectorXd timeOrIndex_;
    Eigen::VectorXd referenceDps_;
    Eigen::Index count_ = 0;
};

void parseCaptureFile(const std::string& path, FrameParser& parser, CaptureSamples& samples) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw CaptureError(path, "cannot be opened");
    }
    SampleBlock block;
    std::array<char, 1 << 16> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        block.clear();
        parser.feed(std::string_view(chunk.data(), static_cast<std::size_t>(in.gcount())), block);
        samples.append(block);
    }
    if (in.bad()) {
        throw CaptureError(path, "read failed");
    }
    block.clear();
    parser.finish(block);
    samples.append(block);
}

std::size_t fileBytes(const std::string& path) {
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    return error ? 0 : static_cast<std::size_t>(bytes);
}

void checkIncreasing(const std::string& path, const TimeAxis& timeS) {
    for (Eigen::Index k = 1; k < timeS.size(); ++k) {
        if (!(timeS[k] > timeS[k - 1])) {
            throw CaptureError(path, "time stamps not increasing at sample " +
                                         std::to_string(k + 1) + ": " +
                                         shortestNumberText(timeS[k]) + " s after " +
                                         shortestNumberText(timeS[k - 1]) +
                                         " s (a board reset or repeated frames)");
        }
    }
}

} // namespace

std::string describeParserStats(const FrameParserStats& stats) {
    return std::to_string(stats.framesOk) + " frames ok, " + std::to_string(stats.badFrames) +
           " bad, " + std::to_string(stats.checksumFailures) + " checksum failures, " +
           std::to_string(stats.overlongLines) + " overlong lines, " +
           std::to_string(stats.resyncBytesSkipped) + " bytes skipped, " +
           std::to_string(stats.droppedSamples) + " dropped samples, " +
           std::to_string(stats.counterRestarts) + " counter restarts, " +
           std::to_string(stats.boardResets) + " board resets";
}

CaptureReadResult readCapture(const std::string& path, const FrameFormat& format,
                              std::optional<double> fsHz) {
    if (fsHz && !(std::isfinite(*fsHz) && *fsHz > 0.0)) {
        throw CaptureError(path, "sample rate must be > 0 Hz, got " + shortestNumberText(*fsHz));
    }
    FrameParser parser(format);
    CaptureSamples samples(format, fileBytes(path));
    parseCaptureFile(path, parser, samples);
    CaptureReadResult result{{}, parser.stats(), parser.lastProblem()};
    if (samples.count() == 0) {
        throw CaptureError(
            path,
            "no good frame for " + format.spec() + " (" + describeParserStats(result.stats) + ")" +
                (result.lastProblem.empty() ? "" : "; last problem at " + result.lastProblem));
    }
    Recording& recording = result.recording;
    samples.moveInto(recording, path, fsHz);
    checkIncreasing(path, recording.timeS);
    try {
        Eigen::VectorXd scratch;
        recording.fsHz = analyseTiming(recording.timeS.valuesIn(scratch), fsHz).fsHz;
    } catch (const TimingError& error) {
        throw CaptureError(path, error.what());
    }
    recording.timeS.compact(recording.fsHz); // without dropped frames, the frame index / fs
    recording.channelNames = Recording::defaultChannelNames(format.gyroCount);
    recording.provenance = "capture:" + path + ":" + format.spec();
    try {
        recording.validate();
    } catch (const std::invalid_argument& error) {
        throw CaptureError(path, error.what());
    }
    return result;
}

} // namespace vgyro
