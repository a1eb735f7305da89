// Allan deviation throughput: 10 million samples of 6 gyros (about 14 h at 200 Hz) to all
// curves (per gyro and the mean of the gyros, 10 points per decade; issue 5's budget is 2 s
// on one core), and, apart from that budget, the curves of both fused outputs as well.
#include "core/analysis/allan.hpp"
#include "core/analysis/fused_allan.hpp"
#include "core/sim/array_simulator.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace vgyro;

constexpr double kFsHz = 200.0;
constexpr double kSamples = 1e7;

const GyroArrayModel& sixGyros() {
    static const GyroArrayModel array = GyroArrayModel::identical(6, kFsHz, 6.2, 100.0);
    return array;
}

const Recording& tenMillionSamplesOfSixGyros() {
    static const Recording recording =
        simulateArray({sixGyros(), RateProfile::constant(0.0), kSamples / kFsHz, 1, {}});
    return recording;
}

void BM_RecordingAllanCurves(benchmark::State& state) {
    const Recording& recording = tenMillionSamplesOfSixGyros();
    for (auto _ : state) {
        std::vector<ChannelAllanCurve> curves = recordingAllanCurves(recording);
        benchmark::DoNotOptimize(curves.data());
    }
    state.counters["samples/s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * kSamples * 6.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RecordingAllanCurves)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same curves plus both filters run over the recording and their outputs' curves.
void BM_FusedAllanCurves(benchmark::State& state) {
    const Recording& recording = tenMillionSamplesOfSixGyros();
    for (auto _ : state) {
        std::vector<ChannelAllanCurve> curves =
            fusedAllanCurves(recording, sixGyros(), 1e3, FilterOptions{});
        benchmark::DoNotOptimize(curves.data());
    }
}
BENCHMARK(BM_FusedAllanCurves)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
