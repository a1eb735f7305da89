// Throughput of the fusion filters: N = 6 gyros, one hour at 200 Hz (720,000 samples), large
// arrays (64 and 256 gyros, identical or different), and the cost of the discrete bandwidth and
// DC gain of one q_omega (what the GUI's q_omega slider asks for on every move).
#include "core/analysis/frequency_response.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/sim/array_simulator.hpp"

#include <benchmark/benchmark.h>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace {

using namespace vgyro;

const Recording& hourOfSixGyros() {
    static const Recording recording = [] {
        const GyroArrayModel array = GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
        return simulateArray({array, RateProfile::swingFromAngle(40.0, 0.25), 3600.0, 1, {}});
    }();
    return recording;
}

const GyroArrayModel& array() {
    static const GyroArrayModel model = GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
    return model;
}

void reportSamples(benchmark::State& state, Eigen::Index samples) {
    state.SetItemsProcessed(state.iterations() * samples);
    state.counters["samples/s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * samples), benchmark::Counter::kIsRate);
}

void BM_DirectTimeVarying(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    FilterOptions options;
    options.steadyStateFastPath = false;
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        DirectFilter filter(array(), 1e4, options);
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DirectTimeVarying)->Unit(benchmark::kMillisecond);

void BM_DifferencingTimeVarying(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    FilterOptions options;
    options.steadyStateFastPath = false;
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        DifferencingFilter filter(array(), options);
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DifferencingTimeVarying)->Unit(benchmark::kMillisecond);

// Large arrays, time-varying (and 6 different gyros, the dense path at the usual size). Identical
// gyros (as above: ARW 6.2 deg/sqrt(h), RRW 100 deg/h/sqrt(h)) run on covariance blocks, O(N) per
// sample; different ones (ARW 5 to 8 deg/sqrt(h), RRW 100 to 300 deg/h/sqrt(h), evenly spread) on
// the dense covariance, O(N^3). Arguments: N, and 1 for identical or 0 for different gyros; 60 s at
// 200 Hz (identical), 5 s (different) or 0.25 s (256 different, about 5 ms a sample).
GyroArrayModel largeArray(int gyroCount, bool identical) {
    if (identical) {
        return GyroArrayModel::identical(gyroCount, 200.0, 6.2, 100.0);
    }
    std::vector<GyroNoise> gyros;
    for (int i = 0; i < gyroCount; ++i) {
        const double spread = static_cast<double>(i) / static_cast<double>(gyroCount - 1);
        gyros.push_back({(5.0 + 3.0 * spread) / 60.0, (100.0 + 200.0 * spread) / 216000.0});
    }
    return GyroArrayModel(gyros, 200.0);
}

const Recording& largeRecording(int gyroCount, bool identical) {
    static std::map<std::pair<int, bool>, Recording> recordings;
    const auto key = std::make_pair(gyroCount, identical);
    auto found = recordings.find(key);
    if (found == recordings.end()) {
        const double durationS = identical ? 60.0 : (gyroCount > 64 ? 0.25 : 5.0);
        found = recordings
                    .emplace(key, simulateArray({largeArray(gyroCount, identical),
                                                 RateProfile::swingFromAngle(40.0, 0.25),
                                                 durationS,
                                                 1,
                                                 {}}))
                    .first;
    }
    return found->second;
}

void BM_DirectTimeVaryingLargeArray(benchmark::State& state) {
    const auto gyroCount = static_cast<int>(state.range(0));
    const bool identical = state.range(1) != 0;
    const Recording& rec = largeRecording(gyroCount, identical);
    const GyroArrayModel model = largeArray(gyroCount, identical);
    FilterOptions options;
    options.steadyStateFastPath = false;
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        DirectFilter filter(model, 1e4, options);
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DirectTimeVaryingLargeArray)
    ->ArgNames({"gyros", "identical"})
    ->Args({64, 1})
    ->Args({256, 1})
    ->Args({64, 0})
    ->Args({256, 0})
    ->Args({6, 0})
    ->Unit(benchmark::kMillisecond);

// The steady-state (modal) path alone: the filter is converged once, outside the timing.
void BM_DirectSteadyState(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    DirectFilter filter(array(), 1e4);
    Eigen::VectorXd out(rec.sampleCount());
    filter.process(rec.ratesDps, out);
    if (!filter.isSteady()) {
        state.SkipWithError("the direct filter did not converge within the hour");
        return;
    }
    for (auto _ : state) {
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DirectSteadyState)->Unit(benchmark::kMillisecond);

// The same two paths while summing the log-likelihood (q_omega tuning by likelihood).
void BM_DirectTimeVaryingWithLikelihood(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    FilterOptions options;
    options.steadyStateFastPath = false;
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        DirectFilter filter(array(), 1e4, options);
        filter.processWithLikelihood(rec.ratesDps, out);
        benchmark::DoNotOptimize(filter.logLikelihood());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DirectTimeVaryingWithLikelihood)->Unit(benchmark::kMillisecond);

void BM_DirectSteadyStateWithLikelihood(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    DirectFilter filter(array(), 1e4);
    Eigen::VectorXd out(rec.sampleCount());
    filter.process(rec.ratesDps, out);
    if (!filter.isSteady()) {
        state.SkipWithError("the direct filter did not converge within the hour");
        return;
    }
    for (auto _ : state) {
        filter.processWithLikelihood(rec.ratesDps, out);
        benchmark::DoNotOptimize(filter.logLikelihood());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_DirectSteadyStateWithLikelihood)->Unit(benchmark::kMillisecond);

// The converged discrete direct filter of one q_omega (argument: log10 q_omega) and its
// -3 dB bandwidth and DC gain, for the ADXRS300-like array above (slow bias modes).
void BM_DirectBandwidthOfOneQOmega(benchmark::State& state) {
    const double qOmega = std::pow(10.0, static_cast<double>(state.range(0)));
    for (auto _ : state) {
        const DiscreteResponse response = discreteDirectResponse(array(), qOmega);
        benchmark::DoNotOptimize(bandwidthHz(response));
        benchmark::DoNotOptimize(response.at(0.0));
    }
}
BENCHMARK(BM_DirectBandwidthOfOneQOmega)->DenseRange(1, 10, 3)->Unit(benchmark::kMillisecond);

// The differencing filter's converged form (independent of q_omega).
void BM_DifferencingSteadyState(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(discreteDifferencingResponse(array()).at(0.0));
    }
}
BENCHMARK(BM_DifferencingSteadyState)->Unit(benchmark::kMillisecond);

} // namespace
