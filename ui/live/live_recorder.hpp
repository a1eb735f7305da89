#pragma once
// Recording a live stream to disk while it runs: the raw bytes as read (<stem>.bin, which
// replays through the same frame format) and the decoded samples as CSV (<stem>.csv, which
// readCsvFile reads back). Data is held in memory and appended in whole lines at
// every flush(); the owner flushes at least once a second, so a crash or an unplugged
// device loses at most that second and the files never end in a partial line.

#include "ui/live/live_source.hpp"

#include <QFile>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro::ui {

// A recording file that cannot be created or written; what() names the file and reason.
class RecordingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RecordingHeader {
    QString sourceDescription; // "serial /dev/ttyUSB0 at 115200 Bd"
    std::string frameFormatSpec;
    std::string timeBaseDescription;
    double nominalFsHz = 0.0; // written as "# fs_hz=" when > 0 (the CSV reader uses it)
    int gyroCount = 0;
    bool hasReference = false;
};

class LiveRecorder {
public:
    // Creates <folder>/<stem>.bin and <stem>.csv, stem = "vgyro-live-<local date-time>"
    // with "-2", "-3", ... appended when those names exist: nothing is ever overwritten.
    // Writes the CSV header at once. Throws RecordingError when the folder or a file
    // cannot be created.
    LiveRecorder(const QString& folder, const RecordingHeader& header);
    // Flushes what is buffered; errors then are lost, call close() to see them.
    ~LiveRecorder();
    LiveRecorder(const LiveRecorder&) = delete;
    LiveRecorder& operator=(const LiveRecorder&) = delete;

    void appendRaw(std::span<const std::uint8_t> bytes);
    // Throws std::invalid_argument for a block of another gyro count or reference layout.
    // A new segment in the block writes its marker (core/io/segment_marker) before its
    // first sample: segmentMarkerLine() for a board reset, reopenedMarkerLine() for a
    // reopened port.
    void appendSamples(const LiveBlock& block);
    // Appends the buffered bytes and lines and syncs them to the device. Throws
    // RecordingError when a write fails (the files keep every complete line before it).
    void flush();
    // Flushes and closes; further appends are errors (std::logic_error).
    void close();

    QString rawPath() const { return raw_.fileName(); }
    QString csvPath() const { return csv_.fileName(); }
    std::uint64_t samplesWritten() const { return samplesWritten_; }
    int segmentCount() const { return segments_; } // 1 until a board reset or reopen

private:
    static void writeAll(QFile& file, std::vector<char>& buffer);

    QFile raw_;
    QFile csv_;
    int gyroCount_;
    bool hasReference_;
    std::vector<char> rawBuffer_;
    std::vector<char> csvBuffer_; // complete lines only
    std::uint64_t samplesBuffered_ = 0;
    std::uint64_t samplesWritten_ = 0;
    bool closed_ = false;
    int segments_ = 1;
};

} // namespace vgyro::ui
