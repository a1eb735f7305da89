#pragma once
// A live source reading an array board over a serial port. The QSerialPort lives in the
// source's own thread (nothing touches it on the GUI thread); bytes are decoded there by
// the frame parser and handed over in batches of at most kBatchInterval of arrivals.

#include "ui/live/live_source.hpp"
#include "ui/live/serial_settings.hpp"
#include "ui/threads/worker_thread.hpp"

#include <QStringList>
#include <chrono>

namespace vgyro::ui {

class SerialPortWorker;

class SerialLiveSource : public LiveSource {
    Q_OBJECT

public:
    // Samples wait at most this long in the port thread before they are published.
    static constexpr std::chrono::milliseconds kBatchInterval{10};
    // Recorded data is appended to its files at least this often.
    static constexpr std::chrono::milliseconds kRecordingFlushInterval{500};
    // While the device is gone, look for it again this often.
    static constexpr std::chrono::milliseconds kReconnectInterval{500};

    // Throws FrameFormatError for an invalid frame format and std::invalid_argument
    // for an empty port name or a bad nominal sample rate, so the panel can say so at once.
    explicit SerialLiveSource(SerialSettings settings, QObject* parent = nullptr);
    ~SerialLiveSource() override;

    // start() and stop() are for the thread that owns this object (the GUI thread).
    void start() override;
    void stop() override;
    QString description() const override;
    const SerialSettings& settings() const { return settings_; }
    // The .bin and .csv files being recorded (empty when not recording or not started).
    QStringList recordingFiles() const;

private:
    friend class SerialPortWorker; // publishes into this source from the port thread
    void setRecordingFiles(const QStringList& files);

    SerialSettings settings_;
    WorkerThread thread_;
    mutable std::mutex filesMutex_;
    QStringList recordingFiles_;
};

} // namespace vgyro::ui
