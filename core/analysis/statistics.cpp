#include "core/analysis/statistics.hpp"

#include "core/model/huge_pages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace vgyro {
namespace {

void requireFinite(double value, const char* what) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(std::string(what) + " must be finite");
    }
}

// Evaluates a ReferenceSignal on a recording's time stamps.
struct ReferenceEvaluator {
    const Recording& recording;

    std::optional<Eigen::VectorXd> operator()(const ReferenceSignal::None&) const {
        return std::nullopt;
    }
    std::optional<Eigen::VectorXd> operator()(const ReferenceSignal::Constant& constant) const {
        requireFinite(constant.valueDps, "constant reference rate");
        return Eigen::VectorXd::Constant(recording.sampleCount(), constant.valueDps);
    }
    std::optional<Eigen::VectorXd> operator()(const ReferenceSignal::Sine& sine) const {
        requireFinite(sine.amplitudeDps, "reference sine amplitude");
        requireFinite(sine.phaseRad, "reference sine phase");
        requireFinite(sine.offsetDps, "reference sine offset");
        if (!(sine.frequencyHz > 0.0) || !std::isfinite(sine.frequencyHz)) {
            throw std::invalid_argument("reference sine frequency must be > 0 Hz and finite");
        }
        const double omegaRadPerS = 2.0 * std::numbers::pi * sine.frequencyHz;
        Eigen::VectorXd scratch;
        const Eigen::VectorXd& timeS = recording.timeS.valuesIn(scratch);
        return (sine.offsetDps +
                sine.amplitudeDps * (omegaRadPerS * timeS.array() + sine.phaseRad).sin())
            .matrix();
    }
    std::optional<Eigen::VectorXd> operator()(const ReferenceSignal::RecordingColumn&) const {
        if (!recording.referenceDps) {
            throw std::invalid_argument("the recording has no reference column");
        }
        return recording.referenceDps;
    }
};

void requireSameLength(const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                       const Eigen::Ref<const Eigen::VectorXd>& referenceDps) {
    if (estimateDps.size() != referenceDps.size()) {
        throw std::invalid_argument("error statistics: " + std::to_string(estimateDps.size()) +
                                    " estimate samples for " + std::to_string(referenceDps.size()) +
                                    " reference samples");
    }
}

[[noreturn]] void throwNotFinite() {
    throw std::invalid_argument("error statistics: samples contain NaN or infinite values");
}

// The error figures of an estimate already checked (at least 2 finite samples, as many as the
// finite reference's) whose mean is known: each is a pass over the samples.
ErrorStatistics checkedErrorStatistics(const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                                       double estimateMeanDps,
                                       const Eigen::Ref<const Eigen::VectorXd>& referenceDps) {
    // Expressions, not a stored error series: an hour of samples is megabytes per copy.
    const auto errorDps = estimateDps.array() - referenceDps.array();
    ErrorStatistics statistics;
    statistics.meanDps = estimateMeanDps;
    statistics.meanErrorDps = errorDps.mean();
    const double varianceDps2 = (errorDps - statistics.meanErrorDps).square().mean();
    statistics.errorStdDps = std::sqrt(varianceDps2);
    // mean(e^2) = var(e) + mean(e)^2, a sum of two non-negative terms: nothing cancels.
    statistics.rmsErrorDps =
        std::sqrt(varianceDps2 + statistics.meanErrorDps * statistics.meanErrorDps);
    statistics.sampleCount = static_cast<std::size_t>(estimateDps.size());
    return statistics;
}

// Mean, error and sine figures; reductions come later, once the baseline is known.
EstimateRow measureEstimate(std::string label, std::optional<double> qOmega,
                            const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                            const TimeAxis& timeS, const ReferenceValuesRef& referenceDps,
                            const ReferenceSignal& reference) {
    if (estimateDps.size() != timeS.size()) {
        throw std::invalid_argument("estimate '" + label + "' has " +
                                    std::to_string(estimateDps.size()) + " samples for " +
                                    std::to_string(timeS.size()) + " time stamps");
    }
    if (estimateDps.size() < 2) {
        throw std::invalid_argument("estimate '" + label + "' needs at least 2 samples");
    }
    if (!estimateDps.allFinite()) {
        throw std::invalid_argument("estimate '" + label + "' contains NaN or infinite values");
    }
    EstimateRow row;
    row.label = std::move(label);
    row.qOmega = qOmega;
    row.meanDps = estimateDps.mean();
    if (referenceDps) {
        requireSameLength(estimateDps, *referenceDps);
        if (!referenceDps->allFinite()) {
            throwNotFinite();
        }
        row.error = checkedErrorStatistics(estimateDps, row.meanDps, *referenceDps); // mean once
    }
    if (const ReferenceSignal::Sine* sine = reference.asSine()) {
        Eigen::VectorXd scratch;
        row.sine = fitSine(timeS.valuesIn(scratch), estimateDps, sine->frequencyHz);
    }
    return row;
}

void applyBaseline(EstimateRow& row, const NoiseBaseline& baseline) {
    if (!row.error) {
        return;
    }
    const double fusedStdDps = row.error->errorStdDps;
    const auto against = [fusedStdDps](std::optional<double> baselineStdDps) {
        return baselineStdDps ? std::optional(reductionFactor(*baselineStdDps, fusedStdDps))
                              : std::nullopt;
    };
    row.reductionVsIndividual = against(baseline.individualStdDps);
    row.reductionVsMean = against(baseline.meanOfGyrosStdDps);
}

template <typename Field>
double averageOver(const std::vector<EstimateRow>& rows, const Field& field) {
    double sum = 0.0;
    for (const EstimateRow& row : rows) {
        sum += field(row);
    }
    return sum / static_cast<double>(rows.size());
}

// The per-gyro figures averaged; phases on the circle so that +pi and -pi agree.
EstimateRow averageRow(const std::vector<EstimateRow>& gyroRows) {
    EstimateRow average;
    average.label = kIndividualAverageLabel;
    average.meanDps = averageOver(gyroRows, [](const EstimateRow& r) { return r.meanDps; });
    const EstimateRow& first = gyroRows.front();
    if (first.error) {
        ErrorStatistics error = *first.error;
        error.meanDps = average.meanDps;
        error.meanErrorDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.error->meanErrorDps; });
        error.errorStdDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.error->errorStdDps; });
        error.rmsErrorDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.error->rmsErrorDps; });
        average.error = error;
    }
    if (first.sine) {
        SineFit sine = *first.sine;
        sine.amplitudeDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.sine->amplitudeDps; });
        sine.phaseRad = wrapPhaseRad(std::atan2(
            averageOver(gyroRows, [](const EstimateRow& r) { return std::sin(r.sine->phaseRad); }),
            averageOver(gyroRows,
                        [](const EstimateRow& r) { return std::cos(r.sine->phaseRad); })));
        sine.offsetDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.sine->offsetDps; });
        sine.residualRmsDps =
            averageOver(gyroRows, [](const EstimateRow& r) { return r.sine->residualRmsDps; });
        average.sine = sine;
    }
    return average;
}

} // namespace

ErrorStatistics errorStatistics(const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                                const Eigen::Ref<const Eigen::VectorXd>& referenceDps) {
    requireSameLength(estimateDps, referenceDps);
    if (estimateDps.size() < 2) {
        throw std::invalid_argument("error statistics need at least 2 samples");
    }
    if (!estimateDps.allFinite() || !referenceDps.allFinite()) {
        throwNotFinite();
    }
    return checkedErrorStatistics(estimateDps, estimateDps.mean(), referenceDps);
}

SampleSpan sampleSpanForTime(const TimeAxis& timeS, double startS, double endS) {
    requireFinite(startS, "span start");
    requireFinite(endS, "span end");
    if (startS > endS) {
        throw std::invalid_argument("span start " + std::to_string(startS) +
                                    " s is after its end " + std::to_string(endS) + " s");
    }
    if (!timeS.allFinite() || !timeS.isNonDecreasing()) {
        throw std::invalid_argument("time stamps must be finite and non-decreasing");
    }
    const std::ptrdiff_t first = lowerBoundIndex(timeS.ref(), timeS.size(), startS);
    const std::ptrdiff_t end = upperBoundIndex(timeS.ref(), timeS.size(), endS);
    if (first >= end) {
        throw std::invalid_argument("no sample between " + std::to_string(startS) + " s and " +
                                    std::to_string(endS) + " s");
    }
    return {first, end - first};
}

std::optional<Eigen::VectorXd> referenceValues(const ReferenceSignal& reference,
                                               const Recording& recording) {
    recording.validate();
    return std::visit(ReferenceEvaluator{recording}, reference.kind);
}

std::shared_ptr<const Eigen::VectorXd>
sharedReferenceValues(const ReferenceSignal& reference,
                      const std::shared_ptr<const Recording>& recording) {
    if (std::holds_alternative<ReferenceSignal::RecordingColumn>(reference.kind)) {
        recording->validate();
        if (!recording->referenceDps) {
            throw std::invalid_argument("the recording has no reference column");
        }
        return {recording, &*recording->referenceDps};
    }
    std::optional<Eigen::VectorXd> values = referenceValues(reference, *recording);
    return values ? std::make_shared<const Eigen::VectorXd>(std::move(*values)) : nullptr;
}

double reductionFactor(double individualStdDps, double fusedStdDps) {
    if (!(individualStdDps >= 0.0) || !(fusedStdDps >= 0.0) || !std::isfinite(individualStdDps) ||
        !std::isfinite(fusedStdDps)) {
        throw std::invalid_argument("reduction factor: 1-sigma values must be >= 0 and finite");
    }
    if (fusedStdDps == 0.0) {
        return individualStdDps == 0.0 ? 1.0 : std::numeric_limits<double>::infinity();
    }
    return individualStdDps / fusedStdDps;
}

EstimateRow describeEstimate(std::string label, std::optional<double> qOmega,
                             const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                             const TimeAxis& timeS, const ReferenceValuesRef& referenceDps,
                             const ReferenceSignal& reference, const NoiseBaseline& baseline) {
    EstimateRow row =
        measureEstimate(std::move(label), qOmega, estimateDps, timeS, referenceDps, reference);
    applyBaseline(row, baseline);
    return row;
}

std::vector<EstimateRow> individualGyroRows(const Recording& recording,
                                            const ReferenceValuesRef& referenceDps,
                                            const ReferenceSignal& reference) {
    recording.validate();
    // Each channel is copied into one contiguous buffer in turn (its reductions are those of a
    // vector; a strided row would sum in another order), the same buffer for all of them: a
    // fresh copy per channel cost as much in page faults as the statistics themselves.
    Eigen::VectorXd channelDps = hugePagedVector(recording.sampleCount());
    std::vector<EstimateRow> rows;
    for (int channel = 0; channel < recording.gyroCount(); ++channel) {
        channelDps = recording.ratesDps.row(channel).transpose();
        rows.push_back(measureEstimate(recording.channelLabel(channel), std::nullopt, channelDps,
                                       recording.timeS, referenceDps, reference));
    }
    rows.push_back(averageRow(rows));
    channelDps = recording.ratesDps.colwise().mean().transpose();
    rows.push_back(measureEstimate(std::string(kMeanOfGyrosLabel), std::nullopt, channelDps,
                                   recording.timeS, referenceDps, reference));
    const NoiseBaseline baseline = noiseBaseline(rows);
    for (EstimateRow& row : rows) {
        applyBaseline(row, baseline);
    }
    return rows;
}

NoiseBaseline noiseBaseline(const std::vector<EstimateRow>& individualRows) {
    // From the back: the summary rows come last, and a channel may share their name.
    const auto errorStdOf = [&individualRows](std::string_view label) -> std::optional<double> {
        const auto it =
            std::find_if(individualRows.rbegin(), individualRows.rend(),
                         [label](const EstimateRow& row) { return row.label == label; });
        if (it == individualRows.rend()) {
            throw std::invalid_argument("the rows have no '" + std::string(label) + "' row");
        }
        return it->error ? std::optional(it->error->errorStdDps) : std::nullopt;
    };
    return {errorStdOf(kIndividualAverageLabel), errorStdOf(kMeanOfGyrosLabel)};
}

ReferenceSignal fittedSineReference(const Recording& recording, double minFrequencyHz,
                                    double maxFrequencyHz) {
    const Eigen::VectorXd target = recording.referenceDps
                                       ? *recording.referenceDps
                                       : Eigen::VectorXd(recording.ratesDps.colwise().mean());
    Eigen::VectorXd scratch;
    const SineFit fit = fitSineEstimatedFrequency(recording.timeS.valuesIn(scratch), target,
                                                  minFrequencyHz, maxFrequencyHz);
    return ReferenceSignal::sine(fit.amplitudeDps, fit.frequencyHz, fit.phaseRad, fit.offsetDps);
}

FrequencyRange defaultSineSearchRange(double fsHz) {
    return {0.01, std::min(10.0, 0.25 * fsHz)};
}

} // namespace vgyro
