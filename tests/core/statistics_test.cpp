#include "core/analysis/fusion_report.hpp"
#include "core/analysis/sine_fit.hpp"
#include "core/analysis/statistics.hpp"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Standard normal numbers by Box-Muller, independent of the simulator's generator.
class GaussianNoise {
public:
    explicit GaussianNoise(std::uint64_t seed)
        : engine_(seed) {}

    double next() {
        // 1 - u in (0, 1] keeps the logarithm finite.
        const double u1 = 1.0 - uniform_(engine_);
        const double u2 = uniform_(engine_);
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }

    Eigen::VectorXd vector(Eigen::Index size, double sigma) {
        Eigen::VectorXd values(size);
        for (double& value : values) {
            value = sigma * next();
        }
        return values;
    }

private:
    std::mt19937_64 engine_;
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

Eigen::VectorXd sineValues(const Eigen::VectorXd& timeS, double amplitude, double frequencyHz,
                           double phaseRad, double offset) {
    Eigen::VectorXd values(timeS.size());
    for (Eigen::Index k = 0; k < timeS.size(); ++k) {
        values(k) = offset + amplitude * std::sin(2.0 * kPi * frequencyHz * timeS(k) + phaseRad);
    }
    return values;
}

// Population standard deviation written out independently of the code under test.
double populationStd(const Eigen::VectorXd& values) {
    double sum = 0.0;
    for (const double v : values) {
        sum += v;
    }
    const double mean = sum / static_cast<double>(values.size());
    double squares = 0.0;
    for (const double v : values) {
        squares += (v - mean) * (v - mean);
    }
    return std::sqrt(squares / static_cast<double>(values.size()));
}

// ---- error statistics --------------------------------------------------------------------

TEST(ErrorStatistics, MatchesHandComputedFigures) {
    // e = {1, 3, 3, 5}: mean 3, squared deviations {4, 0, 0, 4}, squares {1, 9, 9, 25}.
    const Eigen::Vector4d estimate(2.0, 4.0, 4.0, 6.0);
    const Eigen::Vector4d reference(1.0, 1.0, 1.0, 1.0);
    const ErrorStatistics stats = errorStatistics(estimate, reference);
    EXPECT_DOUBLE_EQ(stats.meanDps, 4.0);
    EXPECT_DOUBLE_EQ(stats.meanErrorDps, 3.0);
    EXPECT_DOUBLE_EQ(stats.errorStdDps, std::sqrt(8.0 / 4.0)); // 1/n, not 1/(n-1)
    EXPECT_DOUBLE_EQ(stats.rmsErrorDps, std::sqrt(44.0 / 4.0));
    EXPECT_EQ(stats.sampleCount, 4u);
}

TEST(ErrorStatistics, UsesTheVaryingReference) {
    // e = {-1, 1}: mean 0, std 1, rms 1.
    const Eigen::Vector2d estimate(9.0, 21.0);
    const Eigen::Vector2d reference(10.0, 20.0);
    const ErrorStatistics stats = errorStatistics(estimate, reference);
    EXPECT_DOUBLE_EQ(stats.meanDps, 15.0);
    EXPECT_DOUBLE_EQ(stats.meanErrorDps, 0.0);
    EXPECT_DOUBLE_EQ(stats.errorStdDps, 1.0);
    EXPECT_DOUBLE_EQ(stats.rmsErrorDps, 1.0);
}

TEST(ErrorStatistics, RejectsBadInput) {
    EXPECT_THROW(errorStatistics(Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero()),
                 std::invalid_argument);
    EXPECT_THROW(errorStatistics(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)),
                 std::invalid_argument);
    EXPECT_THROW(errorStatistics(Eigen::Vector2d(1.0, kNaN), Eigen::Vector2d::Zero()),
                 std::invalid_argument);
    EXPECT_THROW(errorStatistics(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, kInf)),
                 std::invalid_argument);
}

// ---- sine fit ----------------------------------------------------------------------------

TEST(SineFit, RecoversNoiselessSineAtKnownFrequency) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(1000, 100.0).values();
    const Eigen::VectorXd value = sineValues(timeS, 2.5, 0.7, -2.0, 1.25);
    const SineFit fit = fitSine(timeS, value, 0.7);
    EXPECT_NEAR(fit.amplitudeDps, 2.5, 1e-9);
    EXPECT_NEAR(fit.phaseRad, -2.0, 1e-9);
    EXPECT_NEAR(fit.offsetDps, 1.25, 1e-9);
    EXPECT_DOUBLE_EQ(fit.frequencyHz, 0.7);
    EXPECT_NEAR(fit.residualRmsDps, 0.0, 1e-9);
}

TEST(SineFit, PhaseRefersToTimeZeroForALateRecord) {
    // Time stamps from 1000 s on: the phase is still that of sin(2 pi f t + phase).
    const Eigen::VectorXd timeS = Recording::uniformTimeS(2000, 200.0).values().array() + 1000.0;
    const Eigen::VectorXd value = sineValues(timeS, 50.0, 0.159155, 3.1, 0.0);
    const SineFit fit = fitSine(timeS, value, 0.159155);
    EXPECT_NEAR(fit.amplitudeDps, 50.0, 1e-9);
    EXPECT_NEAR(fit.phaseRad, 3.1, 1e-9);
    EXPECT_NEAR(fit.offsetDps, 0.0, 1e-9);
}

TEST(SineFit, NegativeAmplitudeBecomesHalfTurnOfPhase) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(500, 50.0).values();
    const Eigen::VectorXd value = sineValues(timeS, -1.0, 1.0, 0.5, 0.0);
    const SineFit fit = fitSine(timeS, value, 1.0);
    EXPECT_NEAR(fit.amplitudeDps, 1.0, 1e-9);
    EXPECT_NEAR(fit.phaseRad, 0.5 - kPi, 1e-9);
}

TEST(SineFit, EstimatesFrequencyFromAWideRange) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(2000, 50.0).values(); // 40 s
    const Eigen::VectorXd value = sineValues(timeS, 62.8, 0.25, 0.3, 0.7);
    const SineFit fit = fitSineEstimatedFrequency(timeS, value, 0.05, 5.0);
    EXPECT_NEAR(fit.frequencyHz, 0.25, 0.25 * 1e-6);
    EXPECT_NEAR(fit.amplitudeDps, 62.8, 62.8 * 1e-6);
    EXPECT_NEAR(fit.phaseRad, 0.3, 1e-6);
    EXPECT_NEAR(fit.offsetDps, 0.7, 1e-5);
}

TEST(SineFit, EstimatedFrequencyIsTheGlobalBestInTheRange) {
    // A strong 2 Hz sine and a weaker 0.3 Hz one: the full range finds 2 Hz, a range that
    // excludes it finds 0.3 Hz. Each leaks a little into the other's fit, hence 1e-3.
    const Eigen::VectorXd timeS = Recording::uniformTimeS(3000, 100.0).values();
    const Eigen::VectorXd value =
        sineValues(timeS, 1.0, 2.0, 0.0, 0.0) + sineValues(timeS, 0.6, 0.3, 1.0, 0.0);
    EXPECT_NEAR(fitSineEstimatedFrequency(timeS, value, 0.05, 5.0).frequencyHz, 2.0, 1e-3);
    EXPECT_NEAR(fitSineEstimatedFrequency(timeS, value, 0.05, 1.0).frequencyHz, 0.3, 1e-3);
}

TEST(SineFit, NoisyAmplitudeWithinThreeStandardErrors) {
    // Theory: for n samples of white noise sigma, std of the amplitude is sigma sqrt(2 / n).
    constexpr Eigen::Index kSamples = 4000;
    constexpr double kSigma = 0.5;
    const Eigen::VectorXd timeS = Recording::uniformTimeS(kSamples, 100.0).values();
    GaussianNoise noise(12345);
    const Eigen::VectorXd value =
        sineValues(timeS, 3.0, 0.5, 0.8, -1.0) + noise.vector(kSamples, kSigma);
    const SineFit fit = fitSine(timeS, value, 0.5);
    const double amplitudeStandardError = kSigma * std::sqrt(2.0 / static_cast<double>(kSamples));
    EXPECT_NEAR(fit.amplitudeDps, 3.0, 3.0 * amplitudeStandardError);
    // The phase standard error is the amplitude's divided by the amplitude.
    EXPECT_NEAR(fit.phaseRad, 0.8, 3.0 * (amplitudeStandardError / 3.0));
    // Residual RMS estimates sigma; its standard error is about sigma / sqrt(2 n).
    EXPECT_NEAR(fit.residualRmsDps, kSigma,
                4.0 * kSigma / std::sqrt(2.0 * static_cast<double>(kSamples)));
}

TEST(SineFit, AmplitudeScatterMatchesTheory) {
    constexpr Eigen::Index kSamples = 500;
    constexpr int kTrials = 400;
    constexpr double kSigma = 0.2;
    const Eigen::VectorXd timeS = Recording::uniformTimeS(kSamples, 100.0).values();
    const Eigen::VectorXd clean = sineValues(timeS, 1.0, 2.0, 0.0, 0.0);
    GaussianNoise noise(777);
    Eigen::VectorXd amplitudes(kTrials);
    for (int trial = 0; trial < kTrials; ++trial) {
        amplitudes(trial) =
            fitSine(timeS, clean + noise.vector(kSamples, kSigma), 2.0).amplitudeDps;
    }
    const double theory = kSigma * std::sqrt(2.0 / static_cast<double>(kSamples));
    // Relative standard error of a sample std over 400 trials is about 3.5 %.
    EXPECT_NEAR(populationStd(amplitudes), theory, 0.15 * theory);
}

TEST(SineFit, RejectsBadInput) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(10, 10.0).values();
    const Eigen::VectorXd value = Eigen::VectorXd::Ones(10);
    EXPECT_THROW(fitSine(timeS.head(2), value.head(2), 1.0), std::invalid_argument);
    EXPECT_THROW(fitSine(timeS, value.head(9), 1.0), std::invalid_argument);
    EXPECT_THROW(fitSine(timeS, value, 0.0), std::invalid_argument);
    EXPECT_THROW(fitSine(timeS, value, -1.0), std::invalid_argument);
    EXPECT_THROW(fitSine(timeS, value, kNaN), std::invalid_argument);
    Eigen::VectorXd withNaN = value;
    withNaN(3) = kNaN;
    EXPECT_THROW(fitSine(timeS, withNaN, 1.0), std::invalid_argument);
    // Five samples 1 s apart at 0.5 Hz all sit on zeros of the sine about their centre.
    EXPECT_THROW(fitSine(Recording::uniformTimeS(5, 1.0).values(), Eigen::VectorXd::Ones(5), 0.5),
                 std::invalid_argument);
}

TEST(SineFit, EstimatedFrequencyRejectsBadRanges) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(100, 10.0).values();
    const Eigen::VectorXd value = sineValues(timeS, 1.0, 1.0, 0.0, 0.0);
    EXPECT_THROW(fitSineEstimatedFrequency(timeS, value, 0.0, 2.0), std::invalid_argument);
    EXPECT_THROW(fitSineEstimatedFrequency(timeS, value, 2.0, 2.0), std::invalid_argument);
    EXPECT_THROW(fitSineEstimatedFrequency(timeS, value, 2.0, 1.0), std::invalid_argument);
    EXPECT_THROW(fitSineEstimatedFrequency(timeS, value, 0.1, kInf), std::invalid_argument);
    EXPECT_THROW(fitSineEstimatedFrequency(timeS, value, 0.1, 1e12), std::invalid_argument);
    EXPECT_THROW(fitSineEstimatedFrequency(Eigen::Vector3d::Ones(), Eigen::Vector3d(1.0, 2.0, 3.0),
                                           0.1, 1.0),
                 std::invalid_argument);
}

TEST(WrapPhase, MapsIntoHalfOpenInterval) {
    EXPECT_NEAR(wrapPhaseRad(0.5), 0.5, 1e-15);
    EXPECT_NEAR(wrapPhaseRad(3.0 * kPi), kPi, 1e-12);
    EXPECT_NEAR(wrapPhaseRad(-kPi), kPi, 1e-15);
    EXPECT_NEAR(wrapPhaseRad(-3.5 * kPi), 0.5 * kPi, 1e-12);
    EXPECT_NEAR(wrapPhaseRad(2.0 * kPi - 0.1), -0.1, 1e-12);
}

// ---- sample spans ------------------------------------------------------------------------

TEST(SampleSpan, SelectsSamplesInsideTheSpanInclusive) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(100, 10.0).values(); // 0, 0.1, ..., 9.9 s
    const SampleSpan both = sampleSpanForTime(timeS, 1.0, 2.0);
    EXPECT_EQ(both.first, 10);
    EXPECT_EQ(both.count, 11);
    const SampleSpan between = sampleSpanForTime(timeS, 1.05, 1.25); // 1.1 and 1.2 s
    EXPECT_EQ(between.first, 11);
    EXPECT_EQ(between.count, 2);
    const SampleSpan pastEnd = sampleSpanForTime(timeS, 9.5, 100.0);
    EXPECT_EQ(pastEnd.first, 95);
    EXPECT_EQ(pastEnd.count, 5);
    const SampleSpan all = sampleSpanForTime(timeS, -1.0, 100.0);
    EXPECT_EQ(all.first, 0);
    EXPECT_EQ(all.count, 100);
}

TEST(SampleSpan, RejectsEmptyAndInvalidSpans) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(100, 10.0).values();
    EXPECT_THROW(sampleSpanForTime(timeS, -5.0, -1.0), std::invalid_argument);
    EXPECT_THROW(sampleSpanForTime(timeS, 1.01, 1.02), std::invalid_argument);
    EXPECT_THROW(sampleSpanForTime(timeS, 2.0, 1.0), std::invalid_argument);
    EXPECT_THROW(sampleSpanForTime(timeS, kNaN, 1.0), std::invalid_argument);
    EXPECT_THROW(sampleSpanForTime(Eigen::Vector3d(0.0, 2.0, 1.0), 0.0, 2.0),
                 std::invalid_argument);
}

// ---- reference signals -------------------------------------------------------------------

Recording twoGyroRecording(Eigen::Index samples, double fsHz) {
    Recording recording;
    recording.fsHz = fsHz;
    recording.timeS = Recording::uniformTimeS(samples, fsHz);
    recording.ratesDps = Eigen::MatrixXd::Zero(2, samples);
    return recording;
}

TEST(RecordingValidation, FindsANonFiniteOrOverlargeValueAtAnyPositionOfAnyArray) {
    Recording base = twoGyroRecording(7, 10.0); // odd lengths: the vectorised pass's tail too
    base.referenceDps = Eigen::VectorXd::Constant(7, 1.0);
    EXPECT_NO_THROW(base.validate());
    for (const double bad : {std::nan(""), kInf, -kInf, 2e100, -2e100}) {
        for (Eigen::Index k = 0; k < 7; ++k) {
            for (int array = 0; array < 4; ++array) {
                Recording broken = base;
                Eigen::VectorXd timeS = base.timeS.values(); // stored stamps, one of them bad
                double& value = array < 2   ? broken.ratesDps(array, k)
                                : array < 3 ? timeS(k)
                                            : (*broken.referenceDps)(k);
                value = bad;
                broken.timeS = timeS;
                const std::string expected = std::isfinite(bad) ? "beyond" : "NaN or infinite";
                try {
                    broken.validate();
                    ADD_FAILURE() << "no error for " << bad << " at " << k << " in " << array;
                } catch (const std::invalid_argument& error) {
                    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
                        << error.what();
                }
            }
        }
    }
    // The bound itself is allowed.
    Recording atBound = base;
    atBound.ratesDps(1, 6) = -1e100;
    EXPECT_NO_THROW(atBound.validate());
}

TEST(ReferenceValues, NoneGivesNothing) {
    EXPECT_FALSE(referenceValues(ReferenceSignal::none(), twoGyroRecording(10, 10.0)));
}

TEST(ReferenceValues, ConstantFillsEverySample) {
    const auto values = referenceValues(ReferenceSignal::constant(25.0), twoGyroRecording(7, 10.0));
    ASSERT_TRUE(values);
    ASSERT_EQ(values->size(), 7);
    for (const double v : *values) {
        EXPECT_EQ(v, 25.0);
    }
}

TEST(ReferenceValues, SineFollowsTheTimeStamps) {
    const Recording recording = twoGyroRecording(300, 100.0);
    const auto values = referenceValues(ReferenceSignal::sine(50.0, 0.159, 0.4, 2.0), recording);
    ASSERT_TRUE(values);
    ASSERT_EQ(values->size(), 300);
    for (Eigen::Index k = 0; k < 300; ++k) {
        const double t = static_cast<double>(k) / 100.0;
        EXPECT_NEAR((*values)(k), 2.0 + 50.0 * std::sin(2.0 * kPi * 0.159 * t + 0.4), 1e-12);
    }
}

TEST(ReferenceValues, ColumnComesFromTheRecording) {
    Recording recording = twoGyroRecording(4, 10.0);
    EXPECT_THROW(referenceValues(ReferenceSignal::recordingColumn(), recording),
                 std::invalid_argument);
    recording.referenceDps = Eigen::Vector4d(1.0, 2.0, 3.0, 4.0);
    const auto values = referenceValues(ReferenceSignal::recordingColumn(), recording);
    ASSERT_TRUE(values);
    EXPECT_EQ(*values, Eigen::Vector4d(1.0, 2.0, 3.0, 4.0));
}

TEST(ReferenceValues, RejectsBadParametersAndRecordings) {
    const Recording recording = twoGyroRecording(10, 10.0);
    EXPECT_THROW(referenceValues(ReferenceSignal::sine(1.0, 0.0), recording),
                 std::invalid_argument);
    EXPECT_THROW(referenceValues(ReferenceSignal::sine(kNaN, 1.0), recording),
                 std::invalid_argument);
    EXPECT_THROW(referenceValues(ReferenceSignal::constant(kNaN), recording),
                 std::invalid_argument);
    Recording broken = recording;
    broken.timeS = Eigen::VectorXd::Zero(3);
    EXPECT_THROW(referenceValues(ReferenceSignal::constant(1.0), broken), std::invalid_argument);
}

TEST(ReferenceSignal, AsSineOnlyForSines) {
    EXPECT_EQ(ReferenceSignal::constant(1.0).asSine(), nullptr);
    const ReferenceSignal sine = ReferenceSignal::sine(2.0, 0.5, 0.1, 0.2);
    ASSERT_NE(sine.asSine(), nullptr);
    EXPECT_EQ(sine.asSine()->frequencyHz, 0.5);
}

// ---- reduction factor --------------------------------------------------------------------

TEST(ReductionFactor, IsIndividualOverFused) {
    EXPECT_DOUBLE_EQ(reductionFactor(0.1797, 0.0592), 0.1797 / 0.0592);
    EXPECT_DOUBLE_EQ(reductionFactor(3.0, 1.5), 2.0);
    EXPECT_EQ(reductionFactor(1.0, 0.0), std::numeric_limits<double>::infinity());
    EXPECT_EQ(reductionFactor(0.0, 0.0), 1.0);
    EXPECT_THROW(reductionFactor(-1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(reductionFactor(1.0, -1.0), std::invalid_argument);
    EXPECT_THROW(reductionFactor(kNaN, 1.0), std::invalid_argument);
    EXPECT_THROW(reductionFactor(1.0, kInf), std::invalid_argument);
}

// ---- table rows --------------------------------------------------------------------------

// Four gyros = reference + independent white noise of std 0.1, 0.2, 0.3, 0.4 deg/s.
struct NoisyArray {
    static constexpr Eigen::Index kSamples = 20000;
    static constexpr double kFsHz = 100.0;
    std::vector<double> sigmas{0.1, 0.2, 0.3, 0.4};
    Recording recording;

    explicit NoisyArray(const ReferenceSignal& reference) {
        recording.fsHz = kFsHz;
        recording.timeS = Recording::uniformTimeS(kSamples, kFsHz);
        recording.ratesDps =
            Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(sigmas.size()), kSamples);
        recording.referenceDps = referenceValues(reference, recording);
        GaussianNoise noise(2024);
        for (std::size_t i = 0; i < sigmas.size(); ++i) {
            recording.ratesDps.row(static_cast<Eigen::Index>(i)) =
                (*recording.referenceDps + noise.vector(kSamples, sigmas[i])).transpose();
        }
    }

    // Standard error of a sample std of kSamples normals: sigma / sqrt(2 n).
    static double stdTolerance(double sigma) {
        return 4.0 * sigma / std::sqrt(2.0 * static_cast<double>(kSamples));
    }
};

TEST(IndividualGyroRows, PerGyroAverageAndMeanOfGyrosMatchTheory) {
    const NoisyArray array(ReferenceSignal::constant(25.0));
    const std::vector<EstimateRow> rows = individualGyroRows(
        array.recording, array.recording.referenceDps, ReferenceSignal::constant(25.0));
    ASSERT_EQ(rows.size(), 6u);
    double stdSum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(rows[i].label, "gyro " + std::to_string(i + 1));
        EXPECT_FALSE(rows[i].qOmega);
        EXPECT_FALSE(rows[i].sine);
        ASSERT_TRUE(rows[i].error);
        EXPECT_NEAR(rows[i].error->errorStdDps, array.sigmas[i],
                    NoisyArray::stdTolerance(array.sigmas[i]));
        EXPECT_NEAR(rows[i].meanDps, 25.0, 4.0 * array.sigmas[i] / std::sqrt(20000.0));
        stdSum += rows[i].error->errorStdDps;
    }

    const EstimateRow& average = rows[4];
    EXPECT_EQ(average.label, kIndividualAverageLabel);
    ASSERT_TRUE(average.error);
    EXPECT_NEAR(average.error->errorStdDps, stdSum / 4.0, 1e-12);
    EXPECT_NEAR(average.reductionVsIndividual.value(), 1.0, 1e-12);

    // The plain mean of independent channels: sqrt(sum sigma_i^2) / N.
    const double meanSigma = std::sqrt(0.01 + 0.04 + 0.09 + 0.16) / 4.0;
    const EstimateRow& mean = rows[5];
    EXPECT_EQ(mean.label, kMeanOfGyrosLabel);
    ASSERT_TRUE(mean.error);
    EXPECT_NEAR(mean.error->errorStdDps, meanSigma, NoisyArray::stdTolerance(meanSigma));
    EXPECT_NEAR(mean.reductionVsMean.value(), 1.0, 1e-12);
    EXPECT_NEAR(mean.reductionVsIndividual.value(), 0.25 / meanSigma, 0.05 * 0.25 / meanSigma);
    // A gyro noisier than the mean of gyros has a reduction below 1 against it.
    EXPECT_LT(rows[3].reductionVsMean.value(), 1.0);
}

TEST(IndividualGyroRows, MeanOfGyrosIsTheChannelAverage) {
    Recording recording = twoGyroRecording(3, 10.0);
    recording.ratesDps << 1.0, 2.0, 3.0, //
        3.0, 6.0, 9.0;
    recording.channelNames = {"left", "right"};
    const std::vector<EstimateRow> rows =
        individualGyroRows(recording, std::nullopt, ReferenceSignal::none());
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0].label, "left");
    EXPECT_EQ(rows[1].label, "right");
    EXPECT_DOUBLE_EQ(rows[0].meanDps, 2.0);
    EXPECT_DOUBLE_EQ(rows[1].meanDps, 6.0);
    EXPECT_DOUBLE_EQ(rows[2].meanDps, 4.0);
    EXPECT_DOUBLE_EQ(rows[3].meanDps, 4.0); // mean of {2, 4, 6}
    for (const EstimateRow& row : rows) {
        EXPECT_FALSE(row.error);
        EXPECT_FALSE(row.reductionVsIndividual);
        EXPECT_FALSE(row.reductionVsMean);
    }
    const NoiseBaseline baseline = noiseBaseline(rows);
    EXPECT_FALSE(baseline.individualStdDps);
    EXPECT_FALSE(baseline.meanOfGyrosStdDps);
}

TEST(IndividualGyroRows, SineRowsCarryFitsAndTheirAverage) {
    // Phase pi: the per-gyro fits scatter to both sides of the wrap at +-pi.
    const ReferenceSignal reference = ReferenceSignal::sine(50.0, 0.159, kPi, 1.0);
    const NoisyArray array(reference);
    const std::vector<EstimateRow> rows =
        individualGyroRows(array.recording, array.recording.referenceDps, reference);
    double amplitudeSum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_TRUE(rows[i].sine);
        const double standardError = array.sigmas[i] * std::sqrt(2.0 / 20000.0);
        EXPECT_NEAR(rows[i].sine->amplitudeDps, 50.0, 4.0 * standardError);
        EXPECT_EQ(rows[i].sine->frequencyHz, 0.159);
        amplitudeSum += rows[i].sine->amplitudeDps;
    }
    ASSERT_TRUE(rows[4].sine);
    EXPECT_NEAR(rows[4].sine->amplitudeDps, amplitudeSum / 4.0, 1e-12);
    // An arithmetic mean of phases either side of the wrap would land near 0.
    EXPECT_NEAR(std::abs(rows[4].sine->phaseRad), kPi, 1e-3);
    ASSERT_TRUE(rows[5].sine);
    EXPECT_NEAR(rows[5].sine->offsetDps, 1.0, 0.01);
}

TEST(DescribeEstimate, ReductionsAgainstTheBaseline) {
    const NoisyArray array(ReferenceSignal::constant(25.0));
    const std::vector<EstimateRow> rows = individualGyroRows(
        array.recording, array.recording.referenceDps, ReferenceSignal::constant(25.0));
    const NoiseBaseline baseline = noiseBaseline(rows);
    ASSERT_TRUE(baseline.individualStdDps);
    EXPECT_EQ(*baseline.individualStdDps, rows[4].error->errorStdDps);
    EXPECT_EQ(*baseline.meanOfGyrosStdDps, rows[5].error->errorStdDps);

    GaussianNoise noise(99);
    const Eigen::VectorXd fused =
        *array.recording.referenceDps + noise.vector(NoisyArray::kSamples, 0.05);
    const EstimateRow row =
        describeEstimate("direct", 1e4, fused, array.recording.timeS, array.recording.referenceDps,
                         ReferenceSignal::constant(25.0), baseline);
    EXPECT_EQ(row.label, "direct");
    ASSERT_TRUE(row.qOmega);
    EXPECT_EQ(*row.qOmega, 1e4);
    ASSERT_TRUE(row.error);
    const double fusedStd = populationStd(fused - *array.recording.referenceDps);
    EXPECT_NEAR(row.error->errorStdDps, fusedStd, 1e-12);
    EXPECT_NEAR(row.reductionVsIndividual.value(), *baseline.individualStdDps / fusedStd, 1e-9);
    EXPECT_NEAR(row.reductionVsMean.value(), *baseline.meanOfGyrosStdDps / fusedStd, 1e-9);
    EXPECT_NEAR(row.reductionVsIndividual.value(), 0.25 / 0.05, 0.05 * 5.0);
}

TEST(FusionReportBuilder, RowsOverTheSpanFromGivenEstimates) {
    const NoisyArray array(ReferenceSignal::constant(25.0));
    const SampleSpan span{5000, 10000};
    FusionReportBuilder builder(array.recording, ReferenceSignal::recordingColumn(), span);
    // An estimate that is exact outside the span and off by 1 deg/s inside it.
    Eigen::VectorXd estimate = *array.recording.referenceDps;
    estimate.segment(span.first, span.count).array() += 1.0;
    builder.addDirect(100.0, estimate, DirectBandwidth{2.5, true});
    builder.addDifferencing(*array.recording.referenceDps);
    const FusionReport report =
        builder.finish(GyroArrayModel::identical(4, NoisyArray::kFsHz, 1.0, 1.0));

    // 2 fused rows, 4 gyros, their average and their mean.
    ASSERT_EQ(report.rows.size(), 8u);
    ASSERT_EQ(report.bandwidthHz.size(), 8u);
    EXPECT_TRUE(report.hasReference);
    EXPECT_TRUE(report.differencingIsPlainMean);
    EXPECT_EQ(report.rows[0].label, "direct");
    EXPECT_EQ(report.rows[0].qOmega.value(), 100.0);
    EXPECT_EQ(report.bandwidthHz[0].value(), 2.5);
    EXPECT_NEAR(report.rows[0].error->meanErrorDps, 1.0, 1e-12);
    EXPECT_NEAR(report.rows[0].error->errorStdDps, 0.0, 1e-12);
    EXPECT_EQ(report.rows[0].error->sampleCount, static_cast<std::size_t>(span.count));
    EXPECT_NEAR(report.rows[1].error->rmsErrorDps, 0.0, 1e-12);
    // The gyro rows cover the span only: gyro 1's error there, computed here.
    const Eigen::VectorXd gyro1Error =
        array.recording.ratesDps.row(0).segment(span.first, span.count).transpose() -
        array.recording.referenceDps->segment(span.first, span.count);
    EXPECT_NEAR(report.rows[2].error->errorStdDps, populationStd(gyro1Error), 1e-12);
    EXPECT_FALSE(report.bandwidthHz[2].has_value());
}

TEST(FusionReportBuilder, RejectsSpansOutsideAndShortEstimates) {
    const NoisyArray array(ReferenceSignal::constant(25.0));
    const auto build = [&](SampleSpan span) {
        return FusionReportBuilder(array.recording, ReferenceSignal::recordingColumn(), span);
    };
    EXPECT_THROW(build({NoisyArray::kSamples - 1, 2}), std::invalid_argument);
    EXPECT_THROW(build({-1, 10}), std::invalid_argument);
    EXPECT_THROW(build({0, 1}), std::invalid_argument);
    FusionReportBuilder builder = build({0, 100});
    EXPECT_THROW(builder.addDifferencing(Eigen::VectorXd::Zero(100)), std::invalid_argument);
    EXPECT_NO_THROW(builder.addDifferencing(Eigen::VectorXd::Zero(NoisyArray::kSamples)));
}

TEST(DescribeEstimate, WithoutReferenceHasOnlyTheMean) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(4, 10.0).values();
    const EstimateRow row =
        describeEstimate("differencing", std::nullopt, Eigen::Vector4d(1.0, 2.0, 3.0, 6.0), timeS,
                         std::nullopt, ReferenceSignal::none(), {0.3, 0.2});
    EXPECT_DOUBLE_EQ(row.meanDps, 3.0);
    EXPECT_FALSE(row.error);
    EXPECT_FALSE(row.sine);
    EXPECT_FALSE(row.reductionVsIndividual);
    EXPECT_FALSE(row.reductionVsMean);
}

TEST(DescribeEstimate, RejectsBadInput) {
    const Eigen::VectorXd timeS = Recording::uniformTimeS(4, 10.0).values();
    const ReferenceSignal none = ReferenceSignal::none();
    EXPECT_THROW(
        describeEstimate("x", std::nullopt, Eigen::Vector3d::Zero(), timeS, std::nullopt, none, {}),
        std::invalid_argument);
    EXPECT_THROW(describeEstimate("x", std::nullopt, Eigen::Vector4d(0.0, kNaN, 0.0, 0.0), timeS,
                                  std::nullopt, none, {}),
                 std::invalid_argument);
    EXPECT_THROW(describeEstimate("x", std::nullopt, Eigen::Vector4d::Zero(), timeS,
                                  Eigen::VectorXd(Eigen::Vector3d::Zero()), none, {}),
                 std::invalid_argument);
}

TEST(NoiseBaseline, NeedsTheSummaryRows) {
    EXPECT_THROW(noiseBaseline({}), std::invalid_argument);
    EstimateRow gyro;
    gyro.label = "gyro 1";
    EXPECT_THROW(noiseBaseline({gyro}), std::invalid_argument);
}

TEST(IndividualGyroRows, RejectsInvalidRecordings) {
    Recording oneGyro = twoGyroRecording(10, 10.0);
    oneGyro.ratesDps = Eigen::MatrixXd::Zero(1, 10);
    EXPECT_THROW(individualGyroRows(oneGyro, std::nullopt, ReferenceSignal::none()),
                 std::invalid_argument);
    const Recording recording = twoGyroRecording(10, 10.0);
    EXPECT_THROW(individualGyroRows(recording, Eigen::VectorXd(Eigen::VectorXd::Zero(9)),
                                    ReferenceSignal::none()),
                 std::invalid_argument);
}

} // namespace
} // namespace vgyro
