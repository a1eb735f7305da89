#pragma once
// The fusion models run incrementally on the blocks of a live stream: each arriving block
// goes through the direct, the differencing and (when chosen) the adaptive filter once. The same
// step makes what a window shows, as immutable shared results: a frame of the last windowS seconds
// (estimates, reference and errors, also decimated to the plots' pixel columns) and the statistics
// of that window. A q_omega change takes effect from the next block; configure() (a new array
// model), setAdaptive() and refilterHistory() re-run the filters over the buffered history.
//
// Threads: the setters and getters may be called from any thread. append(), filterPending(),
// publishFrame() and makeStatistics() belong to one thread at a time (the live filters'
// thread); the filters run outside the lock, so a getter never waits for them.

#include "core/filters/adaptive_direct_filter.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "core/pipeline/live_frame.hpp"
#include "core/pipeline/live_history.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace vgyro {

// What the array looks like once the first samples arrived.
struct LiveShape {
    int gyroCount = 0;
    double fsHz = 0.0; // 1 / median time step of the first samples
};

// The last q_omega change of the direct filter: the estimates from sinceS on are filtered
// with the current q_omega, those before with previousQOmegaDegH.
struct LiveQOmegaChange {
    double sinceS = 0.0;
    double previousQOmegaDegH = 0.0;
    bool operator==(const LiveQOmegaChange&) const = default;
};

// The segment of the stream the history holds (a board reset begins a new one).
struct LiveSegment {
    int number = 1;
    double resetAfterS = 0.0; // the previous segment's last time stamp [s]; NaN in segment 1
};

class LiveComputation {
public:
    // An hour at 1 kHz.
    static constexpr Eigen::Index kMaxHistorySamples = 3'600'000;
    // Samples needed before the shape (N, fs) is known.
    static constexpr Eigen::Index kShapeSamples = 16;
    // The time span of the frames [s]: 10 s unless chosen, from 0.1 s to an hour.
    static constexpr double kDefaultWindowS = 10.0;
    static constexpr double kMinWindowS = 0.1;
    static constexpr double kMaxWindowS = 3600.0;

    LiveComputation();

    // The model to run: the next filterPending() re-filters the whole history with it.
    void configure(const GyroArrayModel& array, const FilterOptions& options, double qOmega);
    // From the next block on.
    void setQOmega(double qOmega);
    // Whether the adaptive model runs, with these options; a change re-filters the history
    // with it at the next filterPending(). Throws std::invalid_argument for bad options.
    void setAdaptive(const std::optional<AdaptiveOptions>& adaptive);
    // The next filterPending() runs both filters again over everything buffered.
    void refilterHistory();
    // The reference of the frames and statistics from the next frame on (a column the stream
    // does not carry gives none).
    void setReference(const ReferenceChoice& reference);
    // The time span of the frames and statistics [s]; throws std::invalid_argument unless > 0.
    void setWindowS(double windowS);
    // The pixel columns of the plots: frames are decimated to them (0: not).
    void setPlotColumns(int columns);

    // The newest frame, null results before the filters have run. Its requests hold the
    // model, the q_omega of the newest estimates and the reference choice.
    LiveFrame latestFrame() const;
    std::optional<LiveShape> shape() const;
    LiveSegment segment() const;
    std::uint64_t samplesReceived() const;
    // The last q_omega change when `window` (a frame's recording) starts before it: the
    // window then holds estimates of two q_omega values. Nullopt once the history was
    // filtered again as a whole (configure, refilterHistory) or the change left the window.
    std::optional<LiveQOmegaChange> qOmegaChangeWithin(const Recording& window) const;

    // The live filters' thread. Appends the blocks to the history; returns the shape when
    // these blocks made it known. A board reset in a block empties the history and the
    // frame: the filters start over on the new segment. Throws std::invalid_argument (a
    // block of another N).
    std::optional<LiveShape> append(const std::vector<LiveBlock>& blocks);
    // Filters what is new (or everything after configure/refilterHistory). Throws what the
    // filters throw; the next call then starts over.
    void filterPending();
    // A frame of what was filtered since the last one; refit: fit a FittedSine reference
    // again (else the last fit is reused between statistics). False when nothing changed.
    bool publishFrame(bool refit);
    // A frame of the newest samples with its report, bandwidth and DC gain (of its request's
    // q_omega); null when the frame is the one of the last statistics. Throws on a report
    // that cannot be made.
    FusionResultPtr makeStatistics();

private:
    ReferenceSignal referenceFor(const ReferenceChoice& choice, const Recording& window,
                                 bool refit);
    const DirectBandwidth& bandwidthFor(const FusionRequest& request);

    mutable std::mutex mutex_;
    LiveHistory history_;                         // guarded by mutex_
    std::optional<LiveShape> shape_;              // guarded by mutex_
    std::shared_ptr<const GyroArrayModel> array_; // guarded by mutex_
    FilterOptions options_;                       // guarded by mutex_
    double qOmega_ = 1e4;                         // guarded by mutex_
    std::optional<AdaptiveOptions> adaptive_;     // guarded by mutex_
    bool rebuild_ = false;                        // guarded by mutex_
    std::uint64_t received_ = 0;                  // guarded by mutex_
    ReferenceChoice reference_;                   // guarded by mutex_
    double windowS_ = kDefaultWindowS;            // guarded by mutex_
    int plotColumns_ = 0;                         // guarded by mutex_
    // Bumped by every change of what a frame shows besides new samples.
    std::uint64_t displayRevision_ = 0;            // guarded by mutex_
    std::optional<LiveQOmegaChange> qOmegaChange_; // guarded by mutex_
    LiveFrame frame_;                              // guarded by mutex_
    // The live filters' thread only.
    std::unique_ptr<DirectFilter> direct_;
    std::unique_ptr<DifferencingFilter> differencing_;
    std::unique_ptr<AdaptiveDirectFilter> adaptiveFilter_; // null when it does not run
    std::optional<AdaptiveOptions> filteredAdaptive_;      // the options adaptiveFilter_ has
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

} // namespace vgyro
