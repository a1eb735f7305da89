#pragma once
// The live filters' thread: a LiveComputation (core/pipeline) driven by the blocks of a live
// source (serial port or replay). Each batch the source announces is appended and filtered in
// this thread; timers there publish a frame up to kFrameInterval apart (frameReady, then
// latestFrame()) and the statistics of the window about once a second (statisticsReady), so
// the GUI thread only draws.

#include "core/pipeline/live_computation.hpp"
#include "ui/fusion/result_metatypes.hpp"
#include "ui/live/live_source.hpp"
#include "ui/threads/worker_thread.hpp"

#include <QObject>
#include <chrono>
#include <memory>

namespace vgyro::ui {

class LiveFusion : public QObject {
    Q_OBJECT
public:
    // At most 30 frames per second; statistics once a second.
    static constexpr std::chrono::milliseconds kFrameInterval{33};
    static constexpr std::chrono::milliseconds kStatisticsInterval{1000};

    explicit LiveFusion(std::shared_ptr<LiveSource> source, QObject* parent = nullptr);
    ~LiveFusion() override;

    // Thread-safe. The model to run: re-filters the whole history with it.
    void configure(const GyroArrayModel& array, const FilterOptions& options, double qOmega);
    // Thread-safe. From the next block on.
    void setQOmega(double qOmega) { computation_.setQOmega(qOmega); }
    // Thread-safe. Both filters again over everything buffered, with the current q_omega.
    void refilterHistory();
    // Thread-safe. Whether the adaptive model runs: a change re-filters the history.
    void setAdaptive(const std::optional<AdaptiveOptions>& adaptive);
    // Thread-safe; see LiveComputation.
    void setReference(const ReferenceChoice& reference) { computation_.setReference(reference); }
    void setWindowS(double windowS) { computation_.setWindowS(windowS); }
    void setPlotColumns(int columns) { computation_.setPlotColumns(columns); }
    LiveFrame latestFrame() const { return computation_.latestFrame(); }
    std::optional<LiveShape> shape() const { return computation_.shape(); }
    std::uint64_t samplesReceived() const { return computation_.samplesReceived(); }
    std::optional<LiveQOmegaChange> qOmegaChangeWithin(const Recording& window) const {
        return computation_.qOmegaChangeWithin(window);
    }
    const std::shared_ptr<LiveSource>& source() const { return source_; }

signals:
    // Once, when enough samples arrived to know N and fs.
    void shapeKnown(vgyro::LiveShape shape);
    void failed(const QString& message);
    // A new frame is ready for latestFrame() (at most every kFrameInterval).
    void frameReady();
    // About once a second while samples arrive: a frame with its report, bandwidth and DC
    // gain (of its request's q_omega).
    void statisticsReady(vgyro::FusionResultPtr result);

private:
    // The live filters' thread.
    void pull();
    void filterPending();
    void publishFrame();
    void publishStatistics();

    std::shared_ptr<LiveSource> source_;
    LiveComputation computation_;
    WorkerThread thread_;
    QObject* worker_ = nullptr; // lives in thread_: receives the queued calls, owns the timers
};

} // namespace vgyro::ui
