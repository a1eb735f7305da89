#include "core/stream/capture_reader.hpp"

#include "core/io/recording_columns.hpp"
#include "core/io/text_format.hpp"

#include <array>
#include <cmath>
#include <fstream>

namespace vgyro {
namespace {

SampleBlock parseCaptureFile(const std::string& path, FrameParser& parser) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw CaptureError(path, "cannot be opened");
    }
    SampleBlock block;
    std::array<char, 1 << 16> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        parser.feed(std::string_view(chunk.data(), static_cast<std::size_t>(in.gcount())), block);
    }
    if (in.bad()) {
        throw CaptureError(path, "read failed");
    }
    parser.finish(block);
    return block;
}

Eigen::VectorXd timeAxis(const std::string& path, const FrameFormat& format,
                         const SampleBlock& block, std::optional<double> fsHz) {
    const Eigen::Index count = block.sampleCount();
    if (format.hasTime) {
        return Eigen::Map<const Eigen::VectorXd>(block.deviceTimeS.data(), count);
    }
    if (!fsHz) {
        throw CaptureError(path, "the frames carry no time stamps: give the sample rate (fs)");
    }
    Eigen::VectorXd timeS(count);
    for (Eigen::Index k = 0; k < count; ++k) {
        timeS[k] = static_cast<double>(block.sampleIndex[static_cast<std::size_t>(k)]) / *fsHz;
    }
    return timeS;
}

void checkIncreasing(const std::string& path, const Eigen::VectorXd& timeS) {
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
    const SampleBlock block = parseCaptureFile(path, parser);
    CaptureReadResult result{{}, parser.stats(), parser.lastProblem()};
    if (block.empty()) {
        throw CaptureError(
            path,
            "no good frame for " + format.spec() + " (" + describeParserStats(result.stats) + ")" +
                (result.lastProblem.empty() ? "" : "; last problem at " + result.lastProblem));
    }
    Recording& recording = result.recording;
    recording.timeS = timeAxis(path, format, block, fsHz);
    checkIncreasing(path, recording.timeS);
    try {
        recording.fsHz = analyseTiming(recording.timeS, fsHz).fsHz;
    } catch (const TimingError& error) {
        throw CaptureError(path, error.what());
    }
    recording.ratesDps = block.ratesDps();
    if (format.hasReference) {
        recording.referenceDps =
            Eigen::Map<const Eigen::VectorXd>(block.referenceDps.data(), block.sampleCount());
    }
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
