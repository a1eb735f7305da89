// Throughput of the adaptive direct model: N = 6 gyros, one hour at 200 Hz (720,000 samples),
// the default bank (11 q_omega models) and others, with and without the effective q_omega per
// sample, for unequal gyros, and in live-sized blocks.
#include "core/filters/adaptive_direct_filter.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/scenarios.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace vgyro;

const GyroArrayModel& array() {
    static const GyroArrayModel model = GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
    return model;
}

// The mixed preset's motion repeated for an hour: the bank keeps switching.
const Recording& hourOfSixGyros() {
    static const Recording recording = [] {
        std::vector<double> starts;
        std::vector<RateProfile> pieces;
        const RateProfile mixed = scenario("mixed", 1).spec.input;
        for (int i = 0; i < 30; ++i) {
            starts.push_back(120.0 * i);
            pieces.push_back(mixed);
        }
        return simulateArray(
            {array(), RateProfile::segments(std::move(starts), std::move(pieces)), 3600.0, 1, {}});
    }();
    return recording;
}

void reportSamples(benchmark::State& state, Eigen::Index samples) {
    state.SetItemsProcessed(state.iterations() * samples);
    state.counters["samples/s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * samples), benchmark::Counter::kIsRate);
}

// Argument: models per decade (1, 2 = the default, 4: banks of 6, 11 and 21 models).
void BM_AdaptiveDirect(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    AdaptiveOptions options;
    options.modelsPerDecade = static_cast<int>(state.range(0));
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        AdaptiveDirectFilter filter(array(), options);
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["models"] = static_cast<double>(qOmegaBankDegH(options).size());
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_AdaptiveDirect)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_AdaptiveDirectWithQOmega(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    Eigen::VectorXd out(rec.sampleCount());
    Eigen::VectorXf qOmegaDegH(rec.sampleCount());
    for (auto _ : state) {
        AdaptiveDirectFilter filter(array());
        filter.process(rec.ratesDps, out, qOmegaDegH);
        benchmark::DoNotOptimize(out.data());
        benchmark::DoNotOptimize(qOmegaDegH.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_AdaptiveDirectWithQOmega)->Unit(benchmark::kMillisecond);

// Unequal ARW: the relative-bias filter (the differencing model's engine) runs in front of the
// bank.
void BM_AdaptiveDirectUnequalGyros(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    std::vector<GyroNoise> noise;
    for (const double scale : {1.0, 1.5, 0.8, 1.2, 1.0, 2.0}) {
        noise.push_back({scale * 6.2 / 60.0, 100.0 / 216000.0});
    }
    const GyroArrayModel unequal(noise, 200.0);
    Eigen::VectorXd out(rec.sampleCount());
    for (auto _ : state) {
        AdaptiveDirectFilter filter(unequal);
        filter.process(rec.ratesDps, out);
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_AdaptiveDirectUnequalGyros)->Unit(benchmark::kMillisecond);

// Live mode: blocks of 20 samples (0.1 s at 200 Hz).
void BM_AdaptiveDirectLiveBlocks(benchmark::State& state) {
    const Recording& rec = hourOfSixGyros();
    Eigen::VectorXd out(rec.sampleCount());
    constexpr Eigen::Index kBlock = 20;
    for (auto _ : state) {
        AdaptiveDirectFilter filter(array());
        for (Eigen::Index start = 0; start + kBlock <= rec.sampleCount(); start += kBlock) {
            filter.process(rec.ratesDps.middleCols(start, kBlock), out.segment(start, kBlock));
        }
        benchmark::DoNotOptimize(out.data());
    }
    reportSamples(state, rec.sampleCount());
}
BENCHMARK(BM_AdaptiveDirectLiveBlocks)->Unit(benchmark::kMillisecond);

} // namespace
