#pragma once
// Which q_omega? The direct model's figure of merit against q_omega [deg/h] over a recording:
// the 1-sigma or RMS error against a reference (smaller is better), or the Gaussian
// log-likelihood of the readings (larger is better; no reference needed). A coarse
// log-spaced grid first, then golden-section refinement on log10 q_omega around the grid's
// best point.
//
// What does not depend on q_omega is computed once (the reference over the span, the
// differencing model's figure). Filter runs for different q_omega are independent, so the
// grid runs on several threads; every result depends on its q_omega alone, so the outcome
// does not depend on the thread count. The callbacks are called on the calling thread
// only, between filter runs.

#include "core/analysis/statistics.hpp"
#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vgyro {

enum class TuningCriterion {
    ErrorStd,      // 1-sigma of estimate - reference over the span [deg/s], minimised
    ErrorRms,      // RMS of estimate - reference over the span [deg/s], minimised
    LogLikelihood, // ln p(readings in the span | readings before it), maximised
};

// "sigma", "rms", "likelihood".
std::string criterionName(TuningCriterion criterion);
bool criterionNeedsReference(TuningCriterion criterion);

struct QOmegaTuningSpec {
    explicit QOmegaTuningSpec(GyroArrayModel arrayModel, FilterOptions filterOptions = {})
        : array(std::move(arrayModel))
        , options(filterOptions) {}

    GyroArrayModel array;
    FilterOptions options;
    TuningCriterion criterion = TuningCriterion::ErrorStd;
    // Figures over this span only; the filters run from the first sample to its end.
    std::optional<SampleSpan> span;
    double minQOmegaDegH = 1.0;
    double maxQOmegaDegH = 1e10;
    int gridPoints = 41; // log-spaced, both ends included
    // Golden section stops when the bracket is this narrow in log10 q_omega (decades); 0.01
    // is 2.3 % in q_omega, over which the curve is flat to a few parts in 1e4.
    double log10Tolerance = 0.01;
    // Filter runs at a time; 0: the machine's hardware threads.
    int threads = 0;
};

struct TuningPoint {
    double qOmegaDegH = 0.0;
    double value = 0.0; // deg/s for the error criteria, the log-likelihood otherwise
};

struct QOmegaTuning {
    TuningCriterion criterion = TuningCriterion::ErrorStd;
    std::vector<TuningPoint> grid;       // ascending q_omega
    std::vector<TuningPoint> refinement; // golden-section evaluations, in the order made
    TuningPoint best;                    // the best of all evaluated points
    // The differencing model's figure (it has no q_omega: a flat line); error criteria only.
    std::optional<double> differencingValue;
    SampleSpan span; // the samples the figures cover
    // The best point is the first or last grid point: the optimum may lie outside the range
    // (e.g. by likelihood on a still record, where q_omega -> 0 explains the data best).
    bool bestAtRangeEnd = false;
};

// Thrown by tuneQOmega when TuningControl::cancelled returns true.
class TuningCancelled : public std::runtime_error {
public:
    TuningCancelled()
        : std::runtime_error("q_omega tuning cancelled") {}
};

struct TuningControl {
    // Asked from every running filter, before each block of samplesPerCheck samples; true
    // stops the tuning (TuningCancelled) within one block, not one whole filter run. May be
    // called from several threads at once.
    std::function<bool()> cancelled;
    long long samplesPerCheck = 16384;
    // Filter runs done and the expected total (grid, refinement and differencing).
    std::function<void(int done, int total)> progress;
};

// Throws std::invalid_argument when the recording, span, range or grid is invalid, the array
// does not match the recording, or an error criterion has no reference (ReferenceSignal::none);
// TuningCancelled when cancelled.
QOmegaTuning tuneQOmega(const Recording& recording, const ReferenceSignal& reference,
                        const QOmegaTuningSpec& spec, const TuningControl& control = {});

// Golden-section search for the minimum of f on [lo, hi], until hi - lo <= tolerance. The
// two first interior points are evaluated together (evaluateTwo), later ones one at a
// time. Every evaluation is appended to visited as (x, f(x)).
struct GoldenSectionResult {
    double x = 0.0;
    double value = 0.0;
};
GoldenSectionResult
goldenSectionMinimum(const std::function<double(double)>& f,
                     const std::function<std::pair<double, double>(double, double)>& evaluateTwo,
                     double lo, double hi, double tolerance,
                     std::vector<std::pair<double, double>>& visited);
// Evaluations goldenSectionMinimum makes for a bracket of this width.
int goldenSectionEvaluations(double width, double tolerance);

} // namespace vgyro
