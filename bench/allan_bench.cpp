// Allan deviation throughput: 10 million samples of 6 gyros (about 14 h at 200 Hz) to all
// curves (per gyro and the mean of the gyros, 10 points per decade).
#include "analysis/allan.hpp"
#include "sim/array_simulator.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace vgyro;

constexpr double kFsHz = 200.0;
constexpr double kSamples = 1e7;

const Recording& tenMillionSamplesOfSixGyros() {
    static const Recording recording = [] {
        const GyroArrayModel array = GyroArrayModel::identical(6, kFsHz, 6.2, 100.0);
        return simulateArray({array, RateProfile::constant(0.0), kSamples / kFsHz, 1, {}});
    }();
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

} // namespace
