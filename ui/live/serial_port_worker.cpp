#include "ui/live/serial_port_worker.hpp"

#include <cmath>
#include <span>

namespace vgyro::ui {

SerialPortWorker::SerialPortWorker(SerialLiveSource& source, SerialSettings settings)
    : source_(source)
    , settings_(std::move(settings))
    , batchTimer_(this)
    , flushTimer_(this)
    , reconnectTimer_(this) {
    batchTimer_.setSingleShot(true);
    batchTimer_.setTimerType(Qt::PreciseTimer);
    connect(&batchTimer_, &QTimer::timeout, this, &SerialPortWorker::publishPending);
    flushTimer_.setInterval(SerialLiveSource::kRecordingFlushInterval);
    connect(&flushTimer_, &QTimer::timeout, this, &SerialPortWorker::flushRecording);
    reconnectTimer_.setInterval(SerialLiveSource::kReconnectInterval);
    connect(&reconnectTimer_, &QTimer::timeout, this, &SerialPortWorker::lookForDevice);
}

SerialPortWorker::~SerialPortWorker() {
    if (port_) {
        readAvailable();
    }
    if (decoder_) {
        publishPending();
    }
    closePort();
    if (recorder_) {
        try {
            recorder_->close();
        } catch (const RecordingError& error) {
            source_.reportError(QString::fromStdString(error.what()));
        }
    }
}

void SerialPortWorker::begin() {
    source_.setState(LiveSource::State::Connecting,
                     QStringLiteral("opening %1").arg(source_.description()));
    decoder_.emplace(settings_.frameFormat, settings_.nominalFsHz, StreamDecoder::Clock::now());
    if (const std::optional<QString> failure = openPort(settings_.portName)) {
        source_.setState(LiveSource::State::Failed, *failure);
        return;
    }
    serialNumber_ = serialNumberOf(settings_.portName);
    QString recordingNote;
    if (!settings_.recordFolder.isEmpty()) {
        try {
            recorder_ = std::make_unique<LiveRecorder>(
                settings_.recordFolder,
                RecordingHeader{source_.description(), settings_.frameFormat.spec(),
                                decoder_->timeBaseDescription(), settings_.nominalFsHz,
                                settings_.frameFormat.gyroCount,
                                settings_.frameFormat.hasReference});
        } catch (const RecordingError& error) {
            closePort();
            source_.setState(LiveSource::State::Failed,
                             QStringLiteral("cannot record: %1").arg(error.what()));
            return;
        }
        source_.setRecordingFiles({recorder_->rawPath(), recorder_->csvPath()});
        recordingNote = QStringLiteral(", recording to %1").arg(recorder_->csvPath());
        flushTimer_.start();
    }
    lastPublish_ = StreamDecoder::Clock::now();
    source_.setState(LiveSource::State::Running,
                     runningMessage(settings_.portName) + recordingNote);
}

std::optional<QString> SerialPortWorker::openPort(const QString& portName) {
    port_ = std::make_unique<QSerialPort>();
    port_->setPortName(portName);
    port_->setBaudRate(settings_.baudRateBd);
    port_->setDataBits(settings_.dataBits);
    port_->setParity(settings_.parity);
    port_->setStopBits(settings_.stopBits);
    port_->setFlowControl(settings_.flowControl);
    if (!port_->open(QIODevice::ReadOnly)) {
        const QString reason = describeOpenError(portName, port_->error(), port_->errorString());
        port_.reset();
        return reason;
    }
    connect(port_.get(), &QSerialPort::readyRead, this, &SerialPortWorker::readAvailable);
    connect(port_.get(), &QSerialPort::errorOccurred, this, &SerialPortWorker::handleError);
    return std::nullopt;
}

void SerialPortWorker::closePort() {
    if (!port_) {
        return;
    }
    port_->disconnect(this);
    port_->close();
    // Possibly inside one of the port's own signals: delete it once that has returned.
    port_.release()->deleteLater();
}

void SerialPortWorker::readAvailable() {
    const QByteArray bytes = port_->readAll();
    if (bytes.isEmpty()) {
        return;
    }
    const auto arrival = StreamDecoder::Clock::now();
    const std::span<const std::uint8_t> data(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                             static_cast<std::size_t>(bytes.size()));
    if (recorder_) {
        recorder_->appendRaw(data);
    }
    decoder_->feed(data, arrival);
    source_.addCounts(decoder_->takeCountIncrements());
    if (decoder_->pendingSampleCount() == 0) {
        return;
    }
    const auto sinceLastPublish = arrival - lastPublish_;
    if (sinceLastPublish >= SerialLiveSource::kBatchInterval) {
        publishPending();
    } else if (!batchTimer_.isActive()) {
        batchTimer_.start(std::chrono::ceil<std::chrono::milliseconds>(
            SerialLiveSource::kBatchInterval - sinceLastPublish));
    }
}

void SerialPortWorker::publishPending() {
    batchTimer_.stop();
    lastPublish_ = StreamDecoder::Clock::now();
    LiveBlock block = decoder_->takeBlock();
    if (block.sampleCount() == 0) {
        return;
    }
    if (recorder_) {
        recorder_->appendSamples(block);
    }
    source_.publish(std::move(block));
}

void SerialPortWorker::flushRecording() {
    if (!recorder_) {
        return;
    }
    try {
        recorder_->flush();
    } catch (const RecordingError& error) {
        // Keep the stream going; the files hold everything before the failed write.
        recorder_.reset();
        flushTimer_.stop();
        source_.reportError(QStringLiteral("recording stopped: %1").arg(error.what()));
    }
}

void SerialPortWorker::handleError(QSerialPort::SerialPortError error) {
    switch (error) {
    case QSerialPort::NoError:
    case QSerialPort::TimeoutError:
        return;
    case QSerialPort::ResourceError:
    case QSerialPort::ReadError: // a tty that hung up reads as end of file
    case QSerialPort::DeviceNotFoundError:
    case QSerialPort::PermissionError:
        deviceLost(describeRunError(settings_.portName, error, port_->errorString()));
        return;
    default:
        source_.reportError(describeRunError(settings_.portName, error, port_->errorString()));
        port_->clearError();
        return;
    }
}

void SerialPortWorker::deviceLost(const QString& reason) {
    // Samples already complete are kept; a frame cut short by the unplug is dropped, so
    // that it is neither finished nor joined to the bytes after a reconnect.
    readAvailable();
    decoder_->dropIncompleteFrame();
    publishPending();
    closePort();
    flushRecording();
    if (settings_.autoReconnect) {
        lostAt_ = StreamDecoder::Clock::now();
        const double lastS = decoder_->lastTakenTimeS();
        const QString lost = std::isnan(lastS)
                                 ? QStringLiteral("port lost before any sample")
                                 : QStringLiteral("port lost at %1 s").arg(lastS, 0, 'g', 10);
        const QString what = serialNumber_.isEmpty()
                                 ? settings_.portName
                                 : QStringLiteral("serial number %1").arg(serialNumber_);
        source_.setState(LiveSource::State::Reconnecting,
                         QStringLiteral("%1: waiting for %2 (%3)").arg(lost, what, reason));
        reconnectTimer_.start();
        return;
    }
    if (recorder_) {
        try {
            recorder_->close();
        } catch (const RecordingError& error) {
            source_.reportError(QString::fromStdString(error.what()));
        }
        flushTimer_.stop();
    }
    source_.setState(LiveSource::State::Failed, reason);
}

void SerialPortWorker::lookForDevice() {
    const QString portName =
        serialNumber_.isEmpty() ? settings_.portName : portWithSerialNumber(serialNumber_);
    if (portName.isEmpty() || openPort(portName).has_value()) {
        return; // not back yet
    }
    reconnectTimer_.stop();
    // Whatever the board sent meanwhile is lost: the samples from here on begin a new
    // segment, so the history and the filters never join the two sides of the gap.
    const auto now = StreamDecoder::Clock::now();
    const std::chrono::duration<double> awayS = now - lostAt_;
    decoder_->breakOff(std::round(awayS.count() * 1000.0) / 1000.0, now); // whole ms, as the CLI
    source_.setState(LiveSource::State::Running,
                     portBackNote(decoder_->pendingGapS(), source_.activity().segment + 1) +
                         QStringLiteral("; ") + runningMessage(portName));
}

QString SerialPortWorker::runningMessage(const QString& portName) const {
    return QStringLiteral("reading %1 at %2 Bd %3, frames %4")
        .arg(portName)
        .arg(settings_.baudRateBd)
        .arg(framingText(settings_), QString::fromStdString(settings_.frameFormat.spec()));
}

} // namespace vgyro::ui
