#include "ui/fusion/live_fusion.hpp"

#include "core/pipeline/background_priority.hpp"

#include <QMetaObject>
#include <QTimer>

namespace vgyro::ui {

LiveFusion::LiveFusion(std::shared_ptr<LiveSource> source, QObject* parent)
    : QObject(parent)
    , source_(std::move(source))
    , thread_(QStringLiteral("live fusion")) {
    registerResultMetatypes();
    auto worker = std::make_unique<QObject>();
    worker_ = worker.get();
    // Runs in the worker thread: one pull per batch the source announces.
    connect(source_.get(), &LiveSource::blocksReady, worker_, [this] { pull(); });
    // The timers belong to the worker thread: made there once it runs.
    thread_.start(std::move(worker), [this] {
        runBehindTheGuiThread();
        auto* frames = new QTimer(worker_);
        connect(frames, &QTimer::timeout, worker_, [this] { publishFrame(); });
        frames->start(kFrameInterval);
        auto* statistics = new QTimer(worker_);
        connect(statistics, &QTimer::timeout, worker_, [this] { publishStatistics(); });
        statistics->start(kStatisticsInterval);
    });
}

LiveFusion::~LiveFusion() {
    disconnect(source_.get(), nullptr, worker_, nullptr);
    thread_.stop();
}

void LiveFusion::configure(const GyroArrayModel& array, const FilterOptions& options,
                           double qOmega) {
    computation_.configure(array, options, qOmega);
    QMetaObject::invokeMethod(
        worker_, [this] { filterPending(); }, Qt::QueuedConnection);
}

void LiveFusion::refilterHistory() {
    computation_.refilterHistory();
    QMetaObject::invokeMethod(
        worker_, [this] { filterPending(); }, Qt::QueuedConnection);
}

void LiveFusion::setAdaptive(const std::optional<AdaptiveOptions>& adaptive) {
    computation_.setAdaptive(adaptive);
    QMetaObject::invokeMethod(
        worker_, [this] { filterPending(); }, Qt::QueuedConnection);
}

void LiveFusion::pull() {
    try {
        if (const auto shape = computation_.append(source_->takeBlocks())) {
            emit shapeKnown(*shape);
        }
    } catch (const std::exception& error) {
        emit failed(QString::fromUtf8(error.what()));
        return;
    }
    filterPending();
}

void LiveFusion::filterPending() {
    try {
        computation_.filterPending();
    } catch (const std::exception& error) {
        emit failed(QString::fromUtf8(error.what()));
    }
}

void LiveFusion::publishFrame() {
    if (computation_.publishFrame(false)) {
        emit frameReady();
    }
}

void LiveFusion::publishStatistics() {
    try {
        if (FusionResultPtr result = computation_.makeStatistics()) {
            emit frameReady();
            emit statisticsReady(std::move(result));
        }
    } catch (const std::exception& error) {
        emit failed(QStringLiteral("statistics: %1").arg(QString::fromUtf8(error.what())));
    }
}

} // namespace vgyro::ui
