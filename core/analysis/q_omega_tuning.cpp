#include "core/analysis/q_omega_tuning.hpp"

#include "core/analysis/fusion_report.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

namespace vgyro {

namespace {

// 1 / golden ratio: the bracket shrinks by this per golden-section step.
const double kInverseGoldenRatio = (std::sqrt(5.0) - 1.0) / 2.0;

SampleSpan checkedTuningSpan(const Recording& recording, const std::optional<SampleSpan>& span) {
    recording.validate();
    const SampleSpan whole{0, recording.sampleCount()};
    if (!span) {
        return whole;
    }
    if (span->first < 0 || span->count < 2 || span->first + span->count > whole.count) {
        throw std::invalid_argument("the tuning span (samples " + std::to_string(span->first) +
                                    " + " + std::to_string(span->count) + ") is not inside the " +
                                    std::to_string(whole.count) + " samples of the recording");
    }
    return *span;
}

void validateSpec(const Recording& recording, const QOmegaTuningSpec& spec) {
    if (recording.gyroCount() != spec.array.gyroCount()) {
        throw std::invalid_argument("the recording has " + std::to_string(recording.gyroCount()) +
                                    " gyro channels, the array model " +
                                    std::to_string(spec.array.gyroCount()));
    }
    validateQOmega(spec.minQOmegaDegH);
    validateQOmega(spec.maxQOmegaDegH);
    if (!(spec.maxQOmegaDegH > spec.minQOmegaDegH)) {
        throw std::invalid_argument("q_omega range: the lower end must be below the upper end");
    }
    if (spec.gridPoints < 2) {
        throw std::invalid_argument("q_omega grid: at least 2 points");
    }
    if (!(spec.log10Tolerance > 0.0) || !std::isfinite(spec.log10Tolerance)) {
        throw std::invalid_argument("q_omega tolerance must be > 0 (decades)");
    }
    if (spec.threads < 0) {
        throw std::invalid_argument("q_omega tuning: thread count must be >= 0");
    }
}

void throwIfCancelled(const TuningControl& control) {
    if (control.cancelled && control.cancelled()) {
        throw TuningCancelled();
    }
}

// filterBlock(first, count) over samples [first, first + count), in blocks of
// control.samplesPerCheck, asking the control before each: a filter state carries over from
// block to block, so the result is the one of a single call.
template <class FilterBlock>
void inCancellableBlocks(Eigen::Index first, Eigen::Index count, const TuningControl& control,
                         FilterBlock&& filterBlock) {
    const Eigen::Index block = std::max<Eigen::Index>(1, control.samplesPerCheck);
    for (Eigen::Index done = 0; done < count; done += block) {
        throwIfCancelled(control);
        filterBlock(first + done, std::min(block, count - done));
    }
}

// The direct model over samples 0 .. end of the span; its figure over the span.
double directValue(const Recording& recording, const QOmegaTuningSpec& spec, const SampleSpan& span,
                   const std::optional<Eigen::VectorXd>& referenceDps, double qOmegaDegH,
                   const TuningControl& control) {
    DirectFilter filter(spec.array, qOmegaDegH, spec.options);
    Eigen::VectorXd estimate(span.first + span.count);
    const auto plain = [&](Eigen::Index first, Eigen::Index count) {
        filter.process(recording.ratesDps.middleCols(first, count), estimate.segment(first, count));
    };
    if (spec.criterion == TuningCriterion::LogLikelihood) {
        inCancellableBlocks(0, span.first, control, plain);
        inCancellableBlocks(
            span.first, span.count, control, [&](Eigen::Index first, Eigen::Index count) {
                filter.processWithLikelihood(recording.ratesDps.middleCols(first, count),
                                             estimate.segment(first, count));
            });
        return filter.logLikelihood();
    }
    inCancellableBlocks(0, estimate.size(), control, plain);
    const ErrorStatistics error = errorStatistics(estimate.tail(span.count), *referenceDps);
    return spec.criterion == TuningCriterion::ErrorStd ? error.errorStdDps : error.rmsErrorDps;
}

double differencingValue(const Recording& recording, const QOmegaTuningSpec& spec,
                         const SampleSpan& span, const Eigen::VectorXd& referenceDps,
                         const TuningControl& control) {
    DifferencingFilter filter(spec.array, spec.options);
    Eigen::VectorXd estimate(span.first + span.count);
    inCancellableBlocks(0, estimate.size(), control, [&](Eigen::Index first, Eigen::Index count) {
        filter.process(recording.ratesDps.middleCols(first, count), estimate.segment(first, count));
    });
    const ErrorStatistics error = errorStatistics(estimate.tail(span.count), referenceDps);
    return spec.criterion == TuningCriterion::ErrorStd ? error.errorStdDps : error.rmsErrorDps;
}

// Runs independent jobs, `threads` at a time (one of them on the calling thread), and asks
// the control between batches. results[i] is jobs[i]'s, whatever the thread count.
class BatchRunner {
public:
    BatchRunner(int threads, const TuningControl& control, int expectedTotal)
        : threads_(threads > 0 ? threads
                               : std::max(1, static_cast<int>(std::thread::hardware_concurrency())))
        , control_(control)
        , total_(expectedTotal) {}

    std::vector<double> run(const std::vector<std::function<double()>>& jobs) {
        std::vector<double> results(jobs.size());
        for (std::size_t first = 0; first < jobs.size();
             first += static_cast<std::size_t>(threads_)) {
            const std::size_t end =
                std::min(jobs.size(), first + static_cast<std::size_t>(threads_));
            runBatch(jobs, first, end, results);
        }
        return results;
    }

    double runOne(const std::function<double()>& job) { return run({job}).front(); }
    void setExpectedTotal(int total) { total_ = total; }

private:
    void runBatch(const std::vector<std::function<double()>>& jobs, std::size_t first,
                  std::size_t end, std::vector<double>& results) {
        throwIfCancelled(control_);
        std::vector<std::exception_ptr> errors(end - first);
        const auto runJob = [&](std::size_t i) {
            try {
                results[i] = jobs[i]();
            } catch (...) {
                errors[i - first] = std::current_exception();
            }
        };
        std::vector<std::thread> workers;
        for (std::size_t i = first + 1; i < end; ++i) {
            workers.emplace_back(runJob, i);
        }
        runJob(first);
        for (std::thread& worker : workers) {
            worker.join();
        }
        for (const std::exception_ptr& error : errors) {
            if (error) {
                std::rethrow_exception(error);
            }
        }
        done_ += static_cast<int>(end - first);
        if (control_.progress) {
            control_.progress(done_, std::max(done_, total_));
        }
    }

    int threads_;
    const TuningControl& control_;
    int total_;
    int done_ = 0;
};

std::vector<double> log10Grid(double minQ, double maxQ, int points) {
    const double lo = std::log10(minQ);
    const double hi = std::log10(maxQ);
    std::vector<double> grid(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        grid[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (points - 1);
    }
    return grid;
}

} // namespace

std::string criterionName(TuningCriterion criterion) {
    switch (criterion) {
    case TuningCriterion::ErrorStd:
        return "sigma";
    case TuningCriterion::ErrorRms:
        return "rms";
    case TuningCriterion::LogLikelihood:
        break;
    }
    return "likelihood";
}

bool criterionNeedsReference(TuningCriterion criterion) {
    return criterion != TuningCriterion::LogLikelihood;
}

int goldenSectionEvaluations(double width, double tolerance) {
    int steps = 0;
    for (double w = width * kInverseGoldenRatio; w > tolerance; w *= kInverseGoldenRatio) {
        ++steps;
    }
    return 2 + steps;
}

GoldenSectionResult
goldenSectionMinimum(const std::function<double(double)>& f,
                     const std::function<std::pair<double, double>(double, double)>& evaluateTwo,
                     double lo, double hi, double tolerance,
                     std::vector<std::pair<double, double>>& visited) {
    double a = lo;
    double b = hi;
    double c = b - kInverseGoldenRatio * (b - a);
    double d = a + kInverseGoldenRatio * (b - a);
    auto [fc, fd] = evaluateTwo(c, d);
    visited.emplace_back(c, fc);
    visited.emplace_back(d, fd);
    // The count fixed in advance, so progress totals are exact: after the first pair the
    // bracket [a, b] keeps shrinking by the same factor.
    const int steps = goldenSectionEvaluations(hi - lo, tolerance) - 2;
    for (int step = 0; step < steps; ++step) {
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - kInverseGoldenRatio * (b - a);
            fc = f(c);
            visited.emplace_back(c, fc);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + kInverseGoldenRatio * (b - a);
            fd = f(d);
            visited.emplace_back(d, fd);
        }
    }
    return fc < fd ? GoldenSectionResult{c, fc} : GoldenSectionResult{d, fd};
}

QOmegaTuning tuneQOmega(const Recording& recording, const ReferenceSignal& reference,
                        const QOmegaTuningSpec& spec, const TuningControl& control) {
    const SampleSpan span = checkedTuningSpan(recording, spec.span);
    validateSpec(recording, spec);
    std::optional<Eigen::VectorXd> referenceDps;
    if (criterionNeedsReference(spec.criterion)) {
        const bool whole = span.first == 0 && span.count == recording.sampleCount();
        referenceDps = referenceValues(reference, whole ? recording : slice(recording, span));
        if (!referenceDps) {
            throw std::invalid_argument("q_omega by " + criterionName(spec.criterion) +
                                        " needs a reference (the true rate)");
        }
    }
    // Minimised: the error, or minus the log-likelihood.
    const double sign = criterionNeedsReference(spec.criterion) ? 1.0 : -1.0;
    const auto value = [&](double log10Q) {
        return directValue(recording, spec, span, referenceDps, std::pow(10.0, log10Q), control);
    };

    const std::vector<double> grid =
        log10Grid(spec.minQOmegaDegH, spec.maxQOmegaDegH, spec.gridPoints);
    const int differencingRuns = referenceDps ? 1 : 0;
    const int firstRuns = spec.gridPoints + differencingRuns;
    // The refinement's share is known once the bracket is: two grid steps wide, one at an end.
    const double gridStep =
        std::log10(spec.maxQOmegaDegH / spec.minQOmegaDegH) / (spec.gridPoints - 1);
    BatchRunner runner(spec.threads, control,
                       firstRuns + goldenSectionEvaluations(2.0 * gridStep, spec.log10Tolerance));

    std::vector<std::function<double()>> jobs;
    for (const double log10Q : grid) {
        jobs.emplace_back([&value, log10Q] { return value(log10Q); });
    }
    if (referenceDps) {
        jobs.emplace_back(
            [&] { return differencingValue(recording, spec, span, *referenceDps, control); });
    }
    const std::vector<double> results = runner.run(jobs);

    QOmegaTuning tuning;
    tuning.criterion = spec.criterion;
    tuning.span = span;
    if (referenceDps) {
        tuning.differencingValue = results.back();
    }
    std::size_t bestIndex = 0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        tuning.grid.push_back({std::pow(10.0, grid[i]), results[i]});
        if (sign * results[i] < sign * results[bestIndex]) {
            bestIndex = i;
        }
    }

    // The bracket around the grid's best point (one grid step either side, inside the range).
    const double lo = grid[bestIndex > 0 ? bestIndex - 1 : 0];
    const double hi = grid[std::min(bestIndex + 1, grid.size() - 1)];
    runner.setExpectedTotal(firstRuns + goldenSectionEvaluations(hi - lo, spec.log10Tolerance));
    std::vector<std::pair<double, double>> visited;
    goldenSectionMinimum([&](double x) { return sign * runner.runOne([&] { return value(x); }); },
                         [&](double x1, double x2) {
                             const std::vector<double> pair =
                                 runner.run({[&] { return value(x1); }, [&] { return value(x2); }});
                             return std::pair{sign * pair[0], sign * pair[1]};
                         },
                         lo, hi, spec.log10Tolerance, visited);

    tuning.best = tuning.grid[bestIndex];
    tuning.bestAtRangeEnd = bestIndex == 0 || bestIndex + 1 == grid.size();
    for (const auto& [log10Q, minimised] : visited) {
        const TuningPoint point{std::pow(10.0, log10Q), sign * minimised};
        tuning.refinement.push_back(point);
        if (sign * point.value < sign * tuning.best.value) {
            tuning.best = point;
        }
    }
    return tuning;
}

} // namespace vgyro
