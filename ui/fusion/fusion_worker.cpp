#include "ui/fusion/fusion_worker.hpp"

#include "core/pipeline/background_priority.hpp"

#include <QMetaObject>

namespace vgyro::ui {

void FusionWorker::submit(FusionRequest request, std::uint64_t generation) {
    {
        QMutexLocker lock(&mutex_);
        waiting_ = std::move(request);
        waitingGeneration_ = generation;
    }
    latestGeneration_ = generation;
    QMetaObject::invokeMethod(this, &FusionWorker::runLatest, Qt::QueuedConnection);
}

void FusionWorker::runLatest() {
    std::optional<FusionRequest> request;
    std::uint64_t generation = 0;
    {
        QMutexLocker lock(&mutex_);
        request.swap(waiting_);
        generation = waitingGeneration_;
    }
    // Several submits queue several calls; the first takes the newest request.
    if (!request || generation != latestGeneration_) {
        return;
    }
    ++runs_;
    try {
        const auto superseded = [this, generation] { return latestGeneration_ != generation; };
        emit finished(computation_.run(*request, generation, superseded));
    } catch (const FusionSuperseded&) {
        // A newer request is queued behind this one.
    } catch (const std::exception& error) {
        emit failed(generation, QString::fromStdString(error.what()));
    }
}

FusionController::FusionController(QObject* parent)
    : QObject(parent)
    , thread_(QStringLiteral("fusion worker"))
    , worker_(new FusionWorker) {
    registerResultMetatypes();
    connect(worker_, &FusionWorker::finished, this, &FusionController::deliver);
    connect(worker_, &FusionWorker::failed, this, [this](quint64 generation, const QString& text) {
        if (generation == generation_) {
            deliveredGeneration_ = generation;
            emit runFailed(text);
        }
    });
    thread_.start(std::unique_ptr<QObject>(worker_), &runBehindTheGuiThread);
}

FusionController::~FusionController() {
    worker_->supersedeAll(++generation_);
    thread_.stop();
}

std::uint64_t FusionController::submit(FusionRequest request) {
    const std::uint64_t generation = ++generation_;
    if (const FusionResultPtr cached = cache_.find(request)) {
        worker_->supersedeAll(generation);
        deliverCached(cached, std::move(request), generation);
    } else {
        worker_->submit(std::move(request), generation);
    }
    return generation;
}

void FusionController::deliverCached(const FusionResultPtr& cached, FusionRequest request,
                                     std::uint64_t generation) {
    // A shallow copy: the series stay shared, only the request's own fields are new.
    auto answer = std::make_shared<FusionResult>(*cached);
    answer->request = std::move(request);
    answer->generation = generation;
    answer->fromCache = true;
    // Queued like a worker's result: a newer submit before it runs makes it stale, and the
    // caller never sees resultReady from inside submit.
    QMetaObject::invokeMethod(
        this, [this, answer = FusionResultPtr(std::move(answer))] { deliver(answer); },
        Qt::QueuedConnection);
}

void FusionController::deliver(const FusionResultPtr& result) {
    if (!result->fromCache) {
        cache_.insert(result); // valid for its inputs even when a newer request superseded it
    }
    if (result->generation != generation_) {
        return; // finished just before a newer request superseded it
    }
    deliveredGeneration_ = result->generation;
    emit resultReady(result);
}

} // namespace vgyro::ui
