#include "ui/live/live_recorder.hpp"

#include "core/io/recording_columns.hpp"
#include "core/io/segment_marker.hpp"
#include "core/io/text_format.hpp"
#include "core/model/recording.hpp"
#include "core/stream/stream_recorder.hpp"

#include <QDateTime>
#include <QDir>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <unistd.h>

namespace vgyro::ui {
namespace {

void appendText(std::vector<char>& buffer, std::string_view text) {
    buffer.insert(buffer.end(), text.begin(), text.end());
}

std::string csvHeaderText(const RecordingHeader& header) {
    std::string text = "# vgyro live recording\n";
    text += "# source: " + header.sourceDescription.toStdString() + "\n";
    text += "# frame format: " + header.frameFormatSpec + "\n";
    text += "# time base: " + header.timeBaseDescription + "\n";
    text += "# started: " + QDateTime::currentDateTime().toString(Qt::ISODateWithMs).toStdString() +
            "\n";
    text += "# units: time_s [s], *_dps [deg/s]\n";
    if (header.nominalFsHz > 0.0) {
        text += "# fs_hz=" + shortestNumberText(header.nominalFsHz) + "\n";
    }
    // The column names writeRecordingCsv gives the same recording.
    Recording layout;
    layout.ratesDps.resize(header.gyroCount, 0);
    if (header.hasReference) {
        layout.referenceDps = Eigen::VectorXd();
    }
    const std::vector<std::string> names = recordingColumnNames(layout);
    for (std::size_t c = 0; c < names.size(); ++c) {
        text += (c == 0 ? "" : ",") + csvField(names[c]);
    }
    return text + "\n";
}

// Opens folder/stem+suffix for both suffixes under the first free stem.
void openNewPair(const QString& folder, QFile& raw, QFile& csv) {
    const QDir dir(folder);
    if (!dir.exists() && !QDir().mkpath(folder)) {
        throw RecordingError("cannot create the recording folder " + folder.toStdString());
    }
    const QString base = QStringLiteral("vgyro-live-") +
                         QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    constexpr int kMaxAttempts = 1000;
    for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
        const QString stem = attempt == 1 ? base : base + QStringLiteral("-%1").arg(attempt);
        raw.setFileName(dir.filePath(stem + QStringLiteral(".bin")));
        csv.setFileName(dir.filePath(stem + QStringLiteral(".csv")));
        if (raw.exists() || csv.exists()) {
            continue;
        }
        const auto mode = QIODevice::WriteOnly | QIODevice::NewOnly | QIODevice::Unbuffered;
        if (!raw.open(mode)) {
            throw RecordingError("cannot create " + raw.fileName().toStdString() + ": " +
                                 raw.errorString().toStdString());
        }
        if (!csv.open(mode)) {
            const std::string reason = csv.errorString().toStdString();
            raw.remove();
            throw RecordingError("cannot create " + csv.fileName().toStdString() + ": " + reason);
        }
        return;
    }
    throw RecordingError("no free recording file name " + base.toStdString() + "* in " +
                         folder.toStdString());
}

} // namespace

LiveRecorder::LiveRecorder(const QString& folder, const RecordingHeader& header)
    : gyroCount_(header.gyroCount)
    , hasReference_(header.hasReference) {
    const std::string headerText = csvHeaderText(header); // throws before files exist
    openNewPair(folder, raw_, csv_);
    appendText(csvBuffer_, headerText);
    flush();
}

LiveRecorder::~LiveRecorder() {
    try {
        close();
    } catch (const std::exception&) {
        // Nothing more can be saved; the files hold every line up to the failed write.
    }
}

void LiveRecorder::appendRaw(std::span<const std::uint8_t> bytes) {
    if (closed_) {
        throw std::logic_error("appendRaw on a closed recording");
    }
    rawBuffer_.insert(rawBuffer_.end(), bytes.begin(), bytes.end());
}

void LiveRecorder::appendSamples(const LiveBlock& block) {
    if (closed_) {
        throw std::logic_error("appendSamples on a closed recording");
    }
    if (block.gyroCount() != gyroCount_ || block.referenceDps.has_value() != hasReference_) {
        throw std::invalid_argument("a block of " + std::to_string(block.gyroCount()) +
                                    " gyros does not fit a recording of " +
                                    std::to_string(gyroCount_));
    }
    const std::size_t columns = static_cast<std::size_t>(gyroCount_) + (hasReference_ ? 2U : 1U);
    const std::size_t rowBytesMax = columns * (kMaxShortestNumberChars + 1);
    auto nextStart = block.segmentStarts.begin();
    for (Eigen::Index k = 0; k < block.sampleCount(); ++k) {
        if (nextStart != block.segmentStarts.end() && nextStart->sample == k) {
            ++segments_;
            appendText(csvBuffer_, nextStart->cause == SegmentCause::PortReopened
                                       ? reopenedMarkerLine(segments_, nextStart->gapS)
                                       : segmentMarkerLine(segments_, nextStart->resetAfterS));
            ++nextStart;
        }
        const std::size_t used = csvBuffer_.size();
        csvBuffer_.resize(used + rowBytesMax);
        char* p = csvBuffer_.data() + used;
        const auto put = [&p](double value) {
            p = std::to_chars(p, p + kMaxShortestNumberChars, value).ptr;
            *p++ = ',';
        };
        put(block.timeS[k]);
        for (Eigen::Index i = 0; i < gyroCount_; ++i) {
            put(block.ratesDps(i, k));
        }
        if (hasReference_) {
            put((*block.referenceDps)[k]);
        }
        p[-1] = '\n'; // the last separator ends the row
        csvBuffer_.resize(static_cast<std::size_t>(p - csvBuffer_.data()));
    }
    samplesBuffered_ += static_cast<std::uint64_t>(block.sampleCount());
}

void LiveRecorder::writeAll(QFile& file, std::vector<char>& buffer) {
    if (buffer.empty()) {
        return;
    }
    const auto size = static_cast<qint64>(buffer.size());
    const qint64 sizeBefore = file.size();
    if (file.write(buffer.data(), size) != size) {
        const std::string reason = file.errorString().toStdString();
        file.resize(sizeBefore); // no partial line at the end (the disk may be full)
        throw RecordingError("writing " + file.fileName().toStdString() + " failed: " + reason);
    }
    buffer.clear();
    // Data on the disk, not only in the page cache, before the next second's data.
    if (::fdatasync(file.handle()) != 0 && errno != EINVAL) {
        throw RecordingError("syncing " + file.fileName().toStdString() +
                             " failed: " + std::strerror(errno));
    }
}

void LiveRecorder::flush() {
    if (closed_) {
        return;
    }
    writeAll(raw_, rawBuffer_);
    writeAll(csv_, csvBuffer_);
    samplesWritten_ += samplesBuffered_;
    samplesBuffered_ = 0;
}

void LiveRecorder::close() {
    if (closed_) {
        return;
    }
    flush();
    closed_ = true;
    raw_.close();
    csv_.close();
}

} // namespace vgyro::ui
