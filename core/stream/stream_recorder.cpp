#include "core/stream/stream_recorder.hpp"

#include "core/io/segment_marker.hpp"
#include "core/io/text_format.hpp"

#include <cerrno>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace vgyro {
namespace {

std::system_error fileError(const std::string& path, const std::string& what) {
    return {errno, std::generic_category(), path + ": " + what};
}

void appendText(std::vector<char>& buffer, const std::string& text) {
    buffer.insert(buffer.end(), text.begin(), text.end());
}

std::string utcStamp() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &utc);
    return text;
}

std::string headerText(const StreamRecordingHeader& header) {
    std::string text = "# vgyro live recording (vgyro-cli record)\n# source: " + header.source +
                       "\n# frame format: " + header.formatSpec +
                       "\n# time base: " + header.timeBase +
                       "\n# units: time_s [s], *_dps [deg/s]\n";
    if (header.nominalFsHz > 0.0) {
        text += "# fs_hz=" + shortestNumberText(header.nominalFsHz) + "\n";
    }
    text += "time_s";
    for (int i = 1; i <= header.gyroCount; ++i) {
        text += ",gyro" + std::to_string(i) + "_dps";
    }
    return text + (header.hasReference ? ",reference_dps\n" : "\n");
}

// Opens a new file; false when the name exists.
int createNew(const std::string& path) {
    return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
}

} // namespace

StreamRecorder::StreamRecorder(const std::string& folder, const StreamRecordingHeader& header)
    : hasReference_(header.hasReference) {
    const std::string stem =
        (std::filesystem::path(folder) / ("vgyro-record-" + utcStamp())).string();
    for (int attempt = 1; rawFd_ < 0; ++attempt) {
        stem_ = attempt == 1 ? stem : stem + "-" + std::to_string(attempt);
        rawPaths_ = {stem_ + ".bin"};
        csvPath_ = stem_ + ".csv";
        rawFd_ = createNew(rawPath());
        if (rawFd_ < 0 && (errno != EEXIST || attempt > 1000)) {
            throw fileError(rawPath(), "cannot create");
        }
        if (rawFd_ >= 0) {
            csvFd_ = createNew(csvPath_);
            if (csvFd_ < 0) {
                const int error = errno;
                ::close(rawFd_);
                ::unlink(rawPath().c_str());
                rawFd_ = -1;
                errno = error;
                if (error != EEXIST) {
                    throw fileError(csvPath_, "cannot create");
                }
            }
        }
    }
    appendText(csvBuffer_, headerText(header));
    flush();
}

StreamRecorder::~StreamRecorder() {
    try {
        flush();
    } catch (const std::system_error&) { // the caller's last flush() reported it
    }
    ::close(rawFd_);
    ::close(csvFd_);
}

void StreamRecorder::appendRaw(std::span<const std::uint8_t> bytes) {
    rawBuffer_.insert(rawBuffer_.end(), bytes.begin(), bytes.end());
}

void StreamRecorder::appendSamples(const SampleBlock& block, const std::vector<double>& timeS) {
    const auto gyros = static_cast<std::size_t>(block.gyroCount);
    auto nextStart = block.segmentStarts.begin();
    for (std::size_t k = 0; k < block.sampleIndex.size(); ++k) {
        if (nextStart != block.segmentStarts.end() && *nextStart == k) {
            const double resetAfterS = k > 0 ? timeS[k - 1] : lastTimeS_;
            segmentCauses_.push_back("board reset at " + shortestNumberText(resetAfterS) + " s");
            appendText(csvBuffer_, segmentMarkerLine(segmentCount(), resetAfterS));
            ++nextStart;
        }
        std::string line = shortestNumberText(timeS[k]);
        for (std::size_t i = 0; i < gyros; ++i) {
            line += "," + shortestNumberText(block.ratesDpsValues[k * gyros + i]);
        }
        if (hasReference_) {
            line += "," + shortestNumberText(block.referenceDps[k]);
        }
        appendText(csvBuffer_, line + "\n");
    }
    if (!timeS.empty()) {
        lastTimeS_ = timeS.back();
    }
    samplesBuffered_ += block.sampleIndex.size();
}

void StreamRecorder::startSegmentAfterGap(double gapS) {
    writeAll(rawFd_, rawPath(), rawBuffer_);
    // Unique: the stems of other recordings end in the date-time or "-<number>".
    const std::string next = stem_ + "-reopened-" + std::to_string(rawPaths_.size()) + ".bin";
    const int fd = createNew(next);
    if (fd < 0) {
        throw fileError(next, "cannot create");
    }
    ::close(rawFd_);
    rawFd_ = fd;
    rawPaths_.push_back(next);
    segmentCauses_.push_back("port reopened after a gap of " + shortestNumberText(gapS) + " s");
    appendText(csvBuffer_, reopenedMarkerLine(segmentCount(), gapS));
}

void StreamRecorder::writeAll(int fd, const std::string& path, std::vector<char>& buffer) {
    std::size_t done = 0;
    while (done < buffer.size()) {
        const ssize_t written = ::write(fd, buffer.data() + done, buffer.size() - done);
        if (written < 0 && errno != EINTR) {
            throw fileError(path, "write failed");
        }
        done += written > 0 ? static_cast<std::size_t>(written) : 0;
    }
    buffer.clear();
    if (::fsync(fd) != 0) {
        throw fileError(path, "sync failed");
    }
}

void StreamRecorder::flush() {
    writeAll(rawFd_, rawPath(), rawBuffer_);
    writeAll(csvFd_, csvPath_, csvBuffer_);
    samplesWritten_ += samplesBuffered_;
    samplesBuffered_ = 0;
}

} // namespace vgyro
