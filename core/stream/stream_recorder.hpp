#pragma once
// Recording a live stream without the GUI: the raw bytes as read (<stem>.bin, which replays
// through the same frame format) and the decoded samples as CSV (<stem>.csv, read by every
// vgyro command). Data are buffered and appended in whole lines at every flush(); the
// caller flushes at least once a second, so a crash or kill loses at most that second and
// the CSV never ends in a partial line. Both files are created new: nothing is overwritten.

#include "core/stream/sample_block.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vgyro {

struct StreamRecordingHeader {
    std::string source;       // "serial /dev/ttyUSB0 at 115200 Bd", "replay capture.bin"
    std::string formatSpec;   // the frame format
    std::string timeBase;     // how time_s was made
    double nominalFsHz = 0.0; // written as "# fs_hz=" when > 0
    int gyroCount = 0;
    bool hasReference = false;
};

class StreamRecorder {
public:
    // Creates <folder>/<stem>.bin and .csv (O_EXCL), stem "vgyro-record-<UTC date-time>"
    // with "-2", "-3"... when those exist, and writes the CSV header. Throws
    // std::system_error naming the file.
    StreamRecorder(const std::string& folder, const StreamRecordingHeader& header);
    ~StreamRecorder();
    StreamRecorder(const StreamRecorder&) = delete;
    StreamRecorder& operator=(const StreamRecorder&) = delete;

    void appendRaw(std::span<const std::uint8_t> bytes);
    // timeS: one time stamp [s] per sample of the block. A board reset in the block
    // (segmentStarts) writes segmentMarkerLine() (core/io/segment_marker) before the new segment's
    // first sample.
    void appendSamples(const SampleBlock& block, const std::vector<double>& timeS);
    // A new segment before the next sample: the port was lost for gapS [s] and reopened.
    // Writes reopenedMarkerLine() (core/io/segment_marker) and goes on in a new raw file,
    // <stem>-reopened-N.bin, so that no replay joins a frame cut by the unplug to the bytes
    // after it. Throws std::system_error naming the file.
    void startSegmentAfterGap(double gapS);
    // Appends what is buffered and syncs both files. Throws std::system_error.
    void flush();

    // The raw file being written; rawPaths(): all of them, one per connection, in order.
    const std::string& rawPath() const { return rawPaths_.back(); }
    const std::vector<std::string>& rawPaths() const { return rawPaths_; }
    const std::string& csvPath() const { return csvPath_; }
    std::uint64_t samplesWritten() const { return samplesWritten_; }
    // 1 + board resets + reopened ports.
    int segmentCount() const { return static_cast<int>(segmentCauses_.size()) + 1; }
    // What began segment 2, 3...: "board reset at 12.5 s", "port reopened after a gap of 3 s".
    const std::vector<std::string>& segmentCauses() const { return segmentCauses_; }

private:
    void writeAll(int fd, const std::string& path, std::vector<char>& buffer);

    std::string stem_; // the files' path without extension
    std::vector<std::string> rawPaths_;
    std::string csvPath_;
    int rawFd_ = -1;
    int csvFd_ = -1;
    bool hasReference_ = false;
    std::vector<char> rawBuffer_;
    std::vector<char> csvBuffer_; // whole lines only
    std::uint64_t samplesBuffered_ = 0;
    std::uint64_t samplesWritten_ = 0;
    std::vector<std::string> segmentCauses_;
    double lastTimeS_ = 0.0; // of the newest sample appended
};

} // namespace vgyro
