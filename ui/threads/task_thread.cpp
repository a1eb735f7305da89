#include "ui/threads/task_thread.hpp"

#include "core/pipeline/background_priority.hpp"

namespace vgyro::ui {

TaskThread::TaskThread(const QString& name)
    : thread_(name) {
    auto worker = std::make_unique<QObject>();
    worker_ = worker.get();
    thread_.start(std::move(worker), &runBehindTheGuiThread);
}

} // namespace vgyro::ui
