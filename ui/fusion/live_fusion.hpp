#pragma once
// Both fusion models run incrementally on the blocks of a live source (serial port or
// replay), in their own thread: each arriving block goes through the direct and the
// differencing filter once. The same thread makes what the window shows, as immutable shared
// results: a frame of the last windowS seconds (estimates, reference and errors) up to
// kFrameInterval apart (frameReady, then latestFrame()), and the statistics of that
// window about once a second (statisticsReady), so the GUI thread only draws. A q_omega
// change takes effect from the next block; configure() (a new array model) and
// refilterHistory() re-run both filters over the buffered history.

#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "ui/fusion/fusion_request.hpp"
#include "ui/fusion/live_frame.hpp"
#include "ui/live/live_source.hpp"

#include <QMutex>
#include <QObject>
#include <QThread>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace vgyro::ui {

// What the array looks like once the first samples arrived.
struct LiveShape {
    int gyroCount = 0;
    double fsHz = 0.0; // 1 / median time step of the first samples
};

// The samples kept, oldest first (up to a cap), with both models' estimates where the
// filters have run. Guarded by LiveFusion's mutex.
class LiveHistory {
public:
    explicit LiveHistory(Eigen::Index maxSamples);
    void append(const LiveBlock& block);
    // Appends the estimates of the samples from index filtered() on.
    void appendEstimates(const Eigen::VectorXd& directDps, const Eigen::VectorXd& differencingDps);
    void clearEstimates();
    Eigen::Index size() const { return static_cast<Eigen::Index>(timeS_.size()); }
    Eigen::Index filtered() const { return static_cast<Eigen::Index>(directDps_.size()); }
    int gyroCount() const { return gyroCount_; }
    bool hasReference() const { return hasReference_; }
    // Samples first .. first + count - 1 as a recording (N x K rates), for the filters.
    Recording recording(Eigen::Index first, Eigen::Index count, double fsHz) const;
    // The last samples within windowS of the newest, with their estimates.
    FusionResultPtr tail(double windowS, double fsHz) const;
    std::uint64_t droppedFromFront() const { return dropped_; }

private:
    void trim();

    Eigen::Index maxSamples_;
    int gyroCount_ = 0;
    bool hasReference_ = false;
    std::vector<double> timeS_;
    std::vector<double> ratesDps_; // N per sample, sample-major
    std::vector<double> referenceDps_;
    std::vector<double> directDps_;
    std::vector<double> differencingDps_;
    std::uint64_t dropped_ = 0;
};

class LiveFusion : public QObject {
    Q_OBJECT
public:
    // An hour at 1 kHz.
    static constexpr Eigen::Index kMaxHistorySamples = 3'600'000;
    // Samples needed before the shape (N, fs) is reported.
    static constexpr Eigen::Index kShapeSamples = 16;
    // At most 30 frames per second; statistics once a second.
    static constexpr std::chrono::milliseconds kFrameInterval{33};
    static constexpr std::chrono::milliseconds kStatisticsInterval{1000};
    // The time span of the frames [s]: 10 s unless chosen, from 0.1 s to an hour.
    static constexpr double kDefaultWindowS = 10.0;
    static constexpr double kMinWindowS = 0.1;
    static constexpr double kMaxWindowS = 3600.0;

    explicit LiveFusion(std::shared_ptr<LiveSource> source, QObject* parent = nullptr);
    ~LiveFusion() override;

    // Thread-safe. The model to run: re-filters the whole history with it.
    void configure(const GyroArrayModel& array, const FilterOptions& options, double qOmega);
    // Thread-safe. From the next block on.
    void setQOmega(double qOmega);
    // Thread-safe. Both filters again over everything buffered, with the current q_omega.
    void refilterHistory();
    // Thread-safe. The reference of the frames and statistics from the next frame on (a
    // column the stream does not carry gives none).
    void setReference(const ReferenceChoice& reference);
    // Thread-safe. The time span of the frames and statistics [s], > 0.
    void setWindowS(double windowS);
    // Thread-safe. The pixel columns of the plots: frames are decimated to them (0: not).
    void setPlotColumns(int columns);
    // Thread-safe: the newest frame, null results before the filters have run. Its requests
    // hold the model, the q_omega of the newest estimates and the reference choice.
    LiveFrame latestFrame() const;
    std::optional<LiveShape> shape() const;
    std::uint64_t samplesReceived() const;
    const std::shared_ptr<LiveSource>& source() const { return source_; }

signals:
    // Once, when enough samples arrived to know N and fs.
    void shapeKnown(vgyro::ui::LiveShape shape);
    void failed(const QString& message);
    // A new frame is ready for latestFrame() (at most every kFrameInterval).
    void frameReady();
    // About once a second while samples arrive: a frame with its report, bandwidth and DC
    // gain (of its request's q_omega).
    void statisticsReady(vgyro::ui::FusionResultPtr result);

private:
    // Worker thread: takes the source's blocks, filters what is new.
    void pull();
    void filterPending();
    // Worker thread: a frame of what was filtered since the last one; refit: fit a
    // FittedSine reference again (else the last fit is reused between statistics).
    void publishFrame(bool refit);
    void publishStatistics();
    ReferenceSignal referenceFor(const ReferenceChoice& choice, const Recording& window,
                                 bool refit);
    const DirectBandwidth& bandwidthFor(const FusionRequest& request);

    std::shared_ptr<LiveSource> source_;
    QThread thread_;
    QObject* worker_; // lives in thread_, receives the queued calls and owns the timers
    mutable QMutex mutex_;
    LiveHistory history_;                         // guarded by mutex_
    std::optional<LiveShape> shape_;              // guarded by mutex_
    std::shared_ptr<const GyroArrayModel> array_; // guarded by mutex_
    FilterOptions options_;                       // guarded by mutex_
    double qOmega_ = 1e4;                         // guarded by mutex_
    bool rebuild_ = false;                        // guarded by mutex_
    std::uint64_t received_ = 0;                  // guarded by mutex_
    ReferenceChoice reference_;                   // guarded by mutex_
    double windowS_ = kDefaultWindowS;            // guarded by mutex_
    int plotColumns_ = 0;                         // guarded by mutex_
    // Bumped by every change of what a frame shows besides new samples.
    std::uint64_t displayRevision_ = 0; // guarded by mutex_
    LiveFrame frame_;                   // guarded by mutex_
    // Worker thread only.
    std::unique_ptr<DirectFilter> direct_;
    std::unique_ptr<DifferencingFilter> differencing_;
    double directQOmega_ = 0.0;
    std::uint64_t filterRuns_ = 0; // estimates appended so far
    // What the last frame showed: filterRuns_ and displayRevision_ when it was made.
    std::optional<std::pair<std::uint64_t, std::uint64_t>> framed_;
    FusionResultPtr statisticsOf_; // the frame the last statistics were made of
    std::optional<ReferenceSignal> lastFit_;
    struct CachedBandwidth {
        std::shared_ptr<const GyroArrayModel> array; // a new one for every configure()
        double qOmega = 0.0;
        DirectBandwidth bandwidth;
    };
    std::optional<CachedBandwidth> bandwidth_;
};

} // namespace vgyro::ui

Q_DECLARE_METATYPE(vgyro::ui::LiveShape)
