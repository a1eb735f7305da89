#pragma once
// A live source that plays a recorded file through the live pipeline, for demos and for
// tuning without hardware: a raw byte capture (.bin, as LiveRecorder writes it) through
// the frame parser, or a Recording (CSV or MATLAB .mat, read with the core readers).
// Samples are released by their time stamps, paced by a timer in the source's thread, at
// real time times a speed factor, or as fast as the consumer takes them.

#include "core/stream/frame_format.hpp"
#include "ui/live/live_source.hpp"
#include "ui/threads/worker_thread.hpp"

#include <QString>
#include <chrono>

namespace vgyro::ui {

struct ReplaySettings {
    enum class FileKind {
        Auto,       // .csv, .tsv, .txt and .mat are recordings, anything else raw bytes
        RawCapture, // bytes of the stream, decoded with frameFormat
        Recording,  // a CSV or .mat recording (by extension: .mat, else CSV)
    };
    QString filePath;
    FileKind kind = FileKind::Auto;
    FrameFormat frameFormat; // raw captures only
    // Raw captures whose frames carry no time field are paced at this rate [Hz].
    double nominalFsHz = 0.0;
    // Playback speed relative to the recorded time: 1 = real time, 10 = ten times faster;
    // 0 = as fast as the consumer takes the blocks (at most maxQueuedSamples()/2 wait).
    double speed = 1.0;

    bool operator==(const ReplaySettings&) const = default;
};

// True for the files FileKind::Auto reads as recordings: .csv, .tsv, .txt and .mat.
bool looksLikeRecordingFile(const QString& path);

class ReplayLiveSource : public LiveSource {
    Q_OBJECT

public:
    // Samples are released at every tick of this timer (paced replay).
    static constexpr std::chrono::milliseconds kTickInterval{5};
    // At most this many samples per published block.
    static constexpr Eigen::Index kMaxBlockSamples = 8192;

    // Throws std::invalid_argument for an empty path or a negative or non-finite speed, and
    // for a raw capture: FrameFormatError for an invalid format, std::invalid_argument
    // when the frames carry no time and nominalFsHz is not positive (nothing to pace by).
    explicit ReplayLiveSource(ReplaySettings settings, QObject* parent = nullptr);
    ~ReplayLiveSource() override;

    void start() override;
    void stop() override;
    QString description() const override;
    const ReplaySettings& settings() const { return settings_; }
    // The kind the file is read as (Auto resolved by its extension).
    ReplaySettings::FileKind resolvedKind() const;

private:
    friend class ReplayWorker; // publishes into this source from the replay thread
    ReplaySettings settings_;
    WorkerThread thread_;
};

} // namespace vgyro::ui
