// q_omega tuning over one hour of N = 6 gyros at 200 Hz (720,000 samples) of the paper's
// turntable swing: the 41-point grid from 1 to 1e10 deg/h plus the golden-section
// refinement, against the reference and by likelihood. Target: <= 3 s on the 2-core
// machine. The runs use every hardware thread, so the wall time is the figure
// (UseRealTime); the process CPU time shows the work.
#include "core/analysis/q_omega_tuning.hpp"
#include "core/sim/array_simulator.hpp"

#include <benchmark/benchmark.h>
#include <string>

namespace {

using namespace vgyro;

const GyroArrayModel& array() {
    static const GyroArrayModel model = GyroArrayModel::identical(6, 200.0, 6.2, 100.0);
    return model;
}

const Recording& hourOfSwing() {
    static const Recording recording =
        simulateArray({array(), RateProfile::swingFromAngle(40.0, 0.25), 3600.0, 1, {}});
    return recording;
}

void tune(benchmark::State& state, TuningCriterion criterion) {
    const Recording& rec = hourOfSwing();
    QOmegaTuningSpec spec(array());
    spec.criterion = criterion;
    const ReferenceSignal reference = criterionNeedsReference(criterion)
                                          ? ReferenceSignal::recordingColumn()
                                          : ReferenceSignal::none();
    std::size_t runs = 0;
    std::string best;
    for (auto _ : state) {
        const QOmegaTuning tuning = tuneQOmega(rec, reference, spec);
        benchmark::DoNotOptimize(tuning.best);
        runs = tuning.grid.size() + tuning.refinement.size();
        best = "best q_omega " + std::to_string(tuning.best.qOmegaDegH) + " deg/h";
    }
    state.counters["filter_runs"] = static_cast<double>(runs);
    state.SetLabel(best);
}

void BM_TuneByReference(benchmark::State& state) {
    tune(state, TuningCriterion::ErrorStd);
}
BENCHMARK(BM_TuneByReference)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_TuneByLikelihood(benchmark::State& state) {
    tune(state, TuningCriterion::LogLikelihood);
}
BENCHMARK(BM_TuneByLikelihood)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

} // namespace
