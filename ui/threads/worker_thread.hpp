#pragma once
// One QObject worker in a QThread of its own. The worker is moved into the thread before
// it starts; it creates its devices and timers in begin(), which runs in that thread, and
// its destructor runs there too, so those objects never cross threads.

#include <QObject>
#include <QThread>
#include <functional>
#include <memory>

namespace vgyro::ui {

class WorkerThread {
public:
    explicit WorkerThread(const QString& name);
    // stop()
    ~WorkerThread();
    WorkerThread(const WorkerThread&) = delete;
    WorkerThread& operator=(const WorkerThread&) = delete;

    // Takes the worker (which must have no parent), starts the thread and queues
    // begin(worker) there; returns at once. Throws std::logic_error while running().
    void start(std::unique_ptr<QObject> worker, std::function<void()> begin);
    // Deletes the worker in its thread (its destructor closes what it opened) and ends the
    // thread; returns when both are done. Does nothing when not running. Not to be called
    // from the worker's own thread.
    void stop();
    bool running() const { return thread_.isRunning(); }

private:
    QThread thread_;
    QObject* worker_ = nullptr; // lives in thread_, owned by this object
};

} // namespace vgyro::ui
