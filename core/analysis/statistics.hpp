#pragma once
// Figures of merit of a rate estimate (docs/model.md, "Figures of merit"; the paper's Tables 2-5):
// mean, error statistics against the true rate, a sine fit for sinusoidal inputs, and
// reduction factors against the individual gyros and against their plain mean.

#include "core/analysis/sine_fit.hpp"
#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace vgyro {

// Error e = estimate - reference.
struct ErrorStatistics {
    double meanDps = 0.0;      // mean of the estimate
    double meanErrorDps = 0.0; // mean of e
    double errorStdDps = 0.0;  // 1-sigma of e, population form sqrt(1/n sum (e - mean e)^2)
    double rmsErrorDps = 0.0;  // sqrt(1/n sum e^2)
    std::size_t sampleCount = 0;
};

// Throws std::invalid_argument when the sizes differ, n < 2 or a value is not finite.
ErrorStatistics errorStatistics(const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                                const Eigen::Ref<const Eigen::VectorXd>& referenceDps);

// Samples first .. first + count - 1 of a record.
struct SampleSpan {
    Eigen::Index first = 0;
    Eigen::Index count = 0;
    bool operator==(const SampleSpan&) const = default;
};

// The samples with startS <= t <= endS on non-decreasing time stamps (a Recording's timeS).
// Throws std::invalid_argument when the bounds are not finite, startS > endS, the time
// stamps decrease somewhere, or no sample falls in the span.
SampleSpan sampleSpanForTime(const TimeAxis& timeS, double startS, double endS);

// What the true rate is.
struct ReferenceSignal {
    struct None {
        bool operator==(const None&) const = default;
    };
    struct Constant {
        double valueDps = 0.0;
        bool operator==(const Constant&) const = default;
    };
    // offsetDps + amplitudeDps * sin(2 pi f t + phaseRad).
    struct Sine {
        double amplitudeDps = 0.0;
        double frequencyHz = 0.0;
        double phaseRad = 0.0;
        double offsetDps = 0.0;
        bool operator==(const Sine&) const = default;
    };
    struct RecordingColumn { // the recording's own referenceDps
        bool operator==(const RecordingColumn&) const = default;
    };

    std::variant<None, Constant, Sine, RecordingColumn> kind;
    bool operator==(const ReferenceSignal&) const = default;

    static ReferenceSignal none() { return {None{}}; }
    static ReferenceSignal constant(double valueDps) { return {Constant{valueDps}}; }
    static ReferenceSignal sine(double amplitudeDps, double frequencyHz, double phaseRad = 0.0,
                                double offsetDps = 0.0) {
        return {Sine{amplitudeDps, frequencyHz, phaseRad, offsetDps}};
    }
    static ReferenceSignal recordingColumn() { return {RecordingColumn{}}; }

    // The sinusoid when the reference is one, else nullptr.
    const Sine* asSine() const { return std::get_if<Sine>(&kind); }
};

// The true rate at each of the recording's time stamps; nullopt for None. Throws
// std::invalid_argument when the recording is invalid, a parameter is not finite, a sine
// frequency is not > 0, or a recording column is asked for and the recording has none.
std::optional<Eigen::VectorXd> referenceValues(const ReferenceSignal& reference,
                                               const Recording& recording);

// The same values as one shared vector, null for None: for RecordingColumn the recording's own
// column (no copy: the pointer keeps the recording alive). Throws as referenceValues.
std::shared_ptr<const Eigen::VectorXd>
sharedReferenceValues(const ReferenceSignal& reference,
                      const std::shared_ptr<const Recording>& recording);

// Reference values [deg/s] for the statistics, wherever they are stored; nullopt without a
// reference.
using ReferenceValuesRef = std::optional<Eigen::Ref<const Eigen::VectorXd>>;

// The true rate of a turntable swing: a sinusoid fitted to the recording's reference column,
// or to the mean of the gyros when it has none, at the best frequency in
// minFrequencyHz..maxFrequencyHz. Throws as fitSineEstimatedFrequency.
ReferenceSignal fittedSineReference(const Recording& recording, double minFrequencyHz,
                                    double maxFrequencyHz);
// The search range used when none is given: 0.01 Hz to min(10 Hz, fs / 4).
struct FrequencyRange {
    double minHz = 0.0;
    double maxHz = 0.0;
};
FrequencyRange defaultSineSearchRange(double fsHz);

// individualStdDps / fusedStdDps: how many times the fused 1-sigma is smaller. A noiseless
// fused estimate gives +infinity (1 when both are 0). Throws std::invalid_argument on a
// negative or non-finite input.
double reductionFactor(double individualStdDps, double fusedStdDps);

// The 1-sigma errors every fused estimate is compared against; absent without a reference.
struct NoiseBaseline {
    std::optional<double> individualStdDps; // average over the gyros
    std::optional<double> meanOfGyrosStdDps;
};

// One row of a results table (CLI and GUI).
struct EstimateRow {
    std::string label; // "direct", "differencing", "gyro 3", "mean of gyros"
    std::optional<double> qOmega;
    double meanDps = 0.0;
    std::optional<ErrorStatistics> error; // when there is a reference
    std::optional<SineFit> sine;          // when the reference is a sinusoid, at its frequency
    std::optional<double> reductionVsIndividual;
    std::optional<double> reductionVsMean;
};

// Figures of one estimate sampled at timeS. Reductions are filled in when there is an error
// and the baseline has the corresponding 1-sigma. Throws std::invalid_argument when the
// sizes differ, n < 2 or a value is not finite.
EstimateRow describeEstimate(std::string label, std::optional<double> qOmega,
                             const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                             const TimeAxis& timeS, const ReferenceValuesRef& referenceDps,
                             const ReferenceSignal& reference, const NoiseBaseline& baseline);

inline constexpr std::string_view kIndividualAverageLabel = "individual (average)";
inline constexpr std::string_view kMeanOfGyrosLabel = "mean of gyros";

// One row per gyro (named after its channel), then kIndividualAverageLabel with the average
// of the per-gyro figures (the paper's "Original Individual Gyroscope" row), then
// kMeanOfGyrosLabel for the plain average of the channels, all with reductions against the
// baseline they define. Throws as describeEstimate and when the recording is invalid.
std::vector<EstimateRow> individualGyroRows(const Recording& recording,
                                            const ReferenceValuesRef& referenceDps,
                                            const ReferenceSignal& reference);

// The baseline defined by the rows of individualGyroRows. Throws std::invalid_argument when
// they do not contain its two summary rows.
NoiseBaseline noiseBaseline(const std::vector<EstimateRow>& individualRows);

} // namespace vgyro
