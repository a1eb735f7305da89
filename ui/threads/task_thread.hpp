#pragma once
// One-shot background jobs (loading a file, the Allan curves, a q_omega sweep) on a
// WorkerThread of their own: run(job, done) queues job() in that thread and done(result) back
// in the thread that owns the TaskThread (the GUI thread), in order. The destructor waits for
// the running job (make it cancellable through its own flag), and a done() of a job that
// finished after the TaskThread began to die is dropped, never called on a dead receiver.

#include "ui/threads/worker_thread.hpp"

#include <QMetaObject>
#include <QObject>
#include <memory>
#include <type_traits>
#include <utility>

namespace vgyro::ui {

class TaskThread {
public:
    explicit TaskThread(const QString& name);
    ~TaskThread() { thread_.stop(); } // before inbox_ goes: no done() lands on a dead inbox
    TaskThread(const TaskThread&) = delete;
    TaskThread& operator=(const TaskThread&) = delete;

    template <typename Job, typename Done> void run(Job job, Done done) {
        ++pending_;
        QMetaObject::invokeMethod(
            worker_,
            [this, job = std::move(job), done = std::move(done)]() mutable {
                auto result = std::make_shared<std::invoke_result_t<Job&>>(job());
                QMetaObject::invokeMethod(
                    &inbox_,
                    [this, result, done = std::move(done)]() mutable {
                        --pending_;
                        done(std::move(*result));
                    },
                    Qt::QueuedConnection);
            },
            Qt::QueuedConnection);
    }

    // Jobs queued or running, or finished with their done() not called yet.
    bool busy() const { return pending_ > 0; }

private:
    QObject inbox_; // in the owner's thread: receives the done() calls
    WorkerThread thread_;
    QObject* worker_ = nullptr; // lives in thread_
    int pending_ = 0;           // the owner's thread only
};

} // namespace vgyro::ui
