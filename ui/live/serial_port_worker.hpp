#pragma once
// The port thread's half of SerialLiveSource: owns the QSerialPort, the decoder and the
// recorder, reacts to readyRead and errors, and looks for an unplugged device again.

#include "ui/live/live_recorder.hpp"
#include "ui/live/serial_live_source.hpp"
#include "ui/live/stream_decoder.hpp"

#include <QObject>
#include <QSerialPort>
#include <QTimer>
#include <memory>
#include <optional>

namespace vgyro::ui {

class SerialPortWorker : public QObject {
    Q_OBJECT

public:
    SerialPortWorker(SerialLiveSource& source, SerialSettings settings);
    // Publishes what is decoded, closes the port and the recording files.
    ~SerialPortWorker() override;
    SerialPortWorker(const SerialPortWorker&) = delete;
    SerialPortWorker& operator=(const SerialPortWorker&) = delete;

    // Opens the port (and the recording); reports the outcome as a state change.
    void begin();

private:
    // Opens portName with the settings; on failure returns the reason in plain words.
    std::optional<QString> openPort(const QString& portName);
    void closePort();
    void readAvailable();
    void handleError(QSerialPort::SerialPortError error);
    void publishPending();
    void flushRecording();
    void lookForDevice();
    void deviceLost(const QString& reason);
    QString runningMessage(const QString& portName) const;

    SerialLiveSource& source_;
    SerialSettings settings_;
    QString serialNumber_; // of the device first opened, for reconnecting
    std::unique_ptr<QSerialPort> port_;
    std::optional<StreamDecoder> decoder_;
    std::unique_ptr<LiveRecorder> recorder_;
    QTimer batchTimer_;
    QTimer flushTimer_;
    QTimer reconnectTimer_;
    StreamDecoder::Clock::time_point lastPublish_;
    StreamDecoder::Clock::time_point lostAt_; // when the port was last lost
};

} // namespace vgyro::ui
