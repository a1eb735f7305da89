#include "ui/threads/worker_thread.hpp"

#include <QMetaObject>
#include <stdexcept>

namespace vgyro::ui {

WorkerThread::WorkerThread(const QString& name) {
    thread_.setObjectName(name);
}

WorkerThread::~WorkerThread() {
    stop();
}

void WorkerThread::start(std::unique_ptr<QObject> worker, std::function<void()> begin) {
    if (thread_.isRunning()) {
        throw std::logic_error("WorkerThread::start while running");
    }
    worker_ = worker.release();
    worker_->moveToThread(&thread_);
    thread_.start();
    QMetaObject::invokeMethod(worker_, std::move(begin), Qt::QueuedConnection);
}

void WorkerThread::stop() {
    if (!thread_.isRunning()) {
        return;
    }
    QMetaObject::invokeMethod(
        worker_, [worker = worker_] { delete worker; }, Qt::BlockingQueuedConnection);
    worker_ = nullptr;
    thread_.quit();
    thread_.wait();
}

} // namespace vgyro::ui
