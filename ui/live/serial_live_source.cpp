#include "ui/live/serial_live_source.hpp"

#include "ui/live/serial_port_worker.hpp"
#include "ui/live/stream_decoder.hpp"

#include <stdexcept>

namespace vgyro::ui {
namespace {

SerialSettings checked(SerialSettings settings) {
    if (settings.portName.trimmed().isEmpty()) {
        throw std::invalid_argument("no serial port chosen");
    }
    if (settings.baudRateBd <= 0) {
        throw std::invalid_argument("the baud rate must be positive, not " +
                                    std::to_string(settings.baudRateBd));
    }
    // Validates the format and the nominal rate the same way the port thread will.
    StreamDecoder(settings.frameFormat, settings.nominalFsHz, StreamDecoder::Clock::now());
    return settings;
}

} // namespace

SerialLiveSource::SerialLiveSource(SerialSettings settings, QObject* parent)
    : LiveSource(parent)
    , settings_(checked(std::move(settings)))
    , thread_(QStringLiteral("serial %1").arg(settings_.portName)) {}

SerialLiveSource::~SerialLiveSource() {
    thread_.stop();
}

void SerialLiveSource::start() {
    if (thread_.running()) {
        return;
    }
    resetForStart();
    setRecordingFiles({});
    auto worker = std::make_unique<SerialPortWorker>(*this, settings_);
    SerialPortWorker* const port = worker.get();
    thread_.start(std::move(worker), [port] { port->begin(); });
}

void SerialLiveSource::stop() {
    if (!thread_.running()) {
        return;
    }
    thread_.stop();
    if (state() != State::Failed) {
        setState(State::Idle, QStringLiteral("stopped"));
    }
}

QString SerialLiveSource::description() const {
    return QStringLiteral("serial %1 at %2 Bd %3")
        .arg(settings_.portName)
        .arg(settings_.baudRateBd)
        .arg(framingText(settings_));
}

QStringList SerialLiveSource::recordingFiles() const {
    const std::lock_guard lock(filesMutex_);
    return recordingFiles_;
}

void SerialLiveSource::setRecordingFiles(const QStringList& files) {
    const std::lock_guard lock(filesMutex_);
    recordingFiles_ = files;
}

} // namespace vgyro::ui
