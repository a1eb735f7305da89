#include "ui/live/replay_live_source.hpp"

#include "ui/live/replay_worker.hpp"
#include "ui/live/stream_decoder.hpp"

#include <QFileInfo>
#include <cmath>
#include <stdexcept>

namespace vgyro::ui {
namespace {

ReplaySettings::FileKind kindOf(const ReplaySettings& settings) {
    if (settings.kind != ReplaySettings::FileKind::Auto) {
        return settings.kind;
    }
    return looksLikeRecordingFile(settings.filePath) ? ReplaySettings::FileKind::Recording
                                                     : ReplaySettings::FileKind::RawCapture;
}

ReplaySettings checked(ReplaySettings settings) {
    if (settings.filePath.isEmpty()) {
        throw std::invalid_argument("no replay file chosen");
    }
    if (!std::isfinite(settings.speed) || settings.speed < 0.0) {
        throw std::invalid_argument("the replay speed must be 0 (as fast as possible) or a "
                                    "positive factor");
    }
    if (kindOf(settings) == ReplaySettings::FileKind::RawCapture) {
        const StreamDecoder decoder(settings.frameFormat, settings.nominalFsHz,
                                    StreamDecoder::Clock::now());
        if (decoder.timeBase() == TimeBase::Arrival) {
            throw std::invalid_argument("the frames carry no time stamps: give the sample rate "
                                        "[Hz] to replay a raw capture");
        }
    }
    return settings;
}

} // namespace

bool looksLikeRecordingFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("csv") || suffix == QLatin1String("tsv") ||
           suffix == QLatin1String("txt") || suffix == QLatin1String("mat");
}

ReplayLiveSource::ReplayLiveSource(ReplaySettings settings, QObject* parent)
    : LiveSource(parent)
    , settings_(checked(std::move(settings)))
    , thread_(QStringLiteral("replay %1").arg(QFileInfo(settings_.filePath).fileName())) {}

ReplayLiveSource::~ReplayLiveSource() {
    thread_.stop();
}

ReplaySettings::FileKind ReplayLiveSource::resolvedKind() const {
    return kindOf(settings_);
}

void ReplayLiveSource::start() {
    if (thread_.running()) {
        return;
    }
    resetForStart();
    auto worker = std::make_unique<ReplayWorker>(*this, settings_);
    ReplayWorker* const replay = worker.get();
    thread_.start(std::move(worker), [replay] { replay->begin(); });
}

void ReplayLiveSource::stop() {
    if (!thread_.running()) {
        return;
    }
    thread_.stop();
    if (state() != State::Failed && state() != State::Finished) {
        setState(State::Idle, QStringLiteral("stopped"));
    }
}

QString ReplayLiveSource::description() const {
    const QString speed = settings_.speed == 0.0 ? QStringLiteral("as fast as possible")
                                                 : QStringLiteral("at %1x").arg(settings_.speed);
    return QStringLiteral("replay %1 %2").arg(QFileInfo(settings_.filePath).fileName(), speed);
}

} // namespace vgyro::ui
