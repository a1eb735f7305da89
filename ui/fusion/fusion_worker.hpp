#pragma once
// Runs both fusion models off the GUI thread (the pattern of Qt's Mandelbrot example): the
// controller lives on the GUI thread and owns a WorkerThread with the worker in it. A new request
// supersedes a waiting or running one (the slider moves faster than a full re-filter); the
// worker checks the generation counter between blocks of samples and drops stale work.
// Results come back as immutable shared data through a queued signal. Recent results are kept
// (FusionResultCache): a request with the inputs of one of them is answered from it, through
// the same queued delivery and generation check, without waking the worker.

#include "core/pipeline/fusion_computation.hpp"
#include "core/pipeline/fusion_result_cache.hpp"
#include "ui/fusion/result_metatypes.hpp"
#include "ui/threads/worker_thread.hpp"

#include <QMutex>
#include <QObject>
#include <atomic>
#include <optional>

namespace vgyro::ui {

// Lives in the worker thread; talk to it only through FusionController.
class FusionWorker : public QObject {
    Q_OBJECT
public:
    // Thread-safe: stores the request as the latest and schedules a run in the worker thread.
    void submit(FusionRequest request, std::uint64_t generation);
    // Thread-safe: the running request stops at its next block, waiting ones are dropped.
    void supersedeAll(std::uint64_t generation) { latestGeneration_ = generation; }
    // Thread-safe: how many requests the worker has started to compute.
    std::uint64_t runCount() const { return runs_; }

signals:
    void finished(vgyro::FusionResultPtr result);
    void failed(quint64 generation, QString message);

private slots:
    void runLatest();

private:
    QMutex mutex_;
    std::optional<FusionRequest> waiting_; // guarded by mutex_
    std::uint64_t waitingGeneration_ = 0;  // guarded by mutex_
    std::atomic<std::uint64_t> latestGeneration_{0};
    std::atomic<std::uint64_t> runs_{0};
    FusionComputation computation_; // worker thread only
};

class FusionController : public QObject {
    Q_OBJECT
public:
    explicit FusionController(QObject* parent = nullptr);
    // Stops a running request at its next block and joins the thread.
    ~FusionController() override;

    // Returns the generation of the request; results of older ones are not delivered. A
    // request with the inputs of a recent result gets a copy of it (fromCache, this
    // generation) and stops the worker's older request.
    std::uint64_t submit(FusionRequest request);
    bool isBusy() const { return deliveredGeneration_ < generation_; }
    // How many requests the worker has started to compute (the observable cost of a request,
    // for tests and benchmarks).
    std::uint64_t workerRunCount() const { return worker_->runCount(); }

signals:
    // The result of the newest request (never of a superseded one).
    void resultReady(vgyro::FusionResultPtr result);
    void runFailed(QString message);

private:
    void deliver(const FusionResultPtr& result);
    // Queues the cached result as this generation's answer.
    void deliverCached(const FusionResultPtr& cached, FusionRequest request,
                       std::uint64_t generation);

    WorkerThread thread_;
    FusionWorker* worker_; // lives in thread_, deleted there when it stops
    std::uint64_t generation_ = 0;
    std::uint64_t deliveredGeneration_ = 0;
    FusionResultCache cache_; // every computed result, also one that came too late to show
};

} // namespace vgyro::ui
