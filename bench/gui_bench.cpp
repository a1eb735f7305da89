// The real main window driven offscreen, for issue 4's and 14's targets on one hour of six gyros
// at 200 Hz (720,000 samples): opening the file to a first full picture, moving the q_omega
// slider to a new value and back to a recent one (cached), each to the repainted plots and
// table, the Tuning tab's 41 points plus the refined optimum (issue 11: <= 3 s), while a 1 ms
// timer measures how long the GUI thread's event loop was blocked (counter gui_max_block_ms).
// Wall time (UseManualTime); the CPU column is the GUI thread's (also counter gui_cpu_ms;
// worker_cpu_ms is every other thread's: the fusion worker and its helpers).
#include "bench/qt_benchmark_main.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/noise_header.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/views/tuning_view.hpp"

#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSlider>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <ctime>
#include <sys/resource.h>

namespace {

using namespace vgyro;

constexpr double kFsHz = 200.0;
constexpr double kDurationS = 3600.0;
constexpr int kGyros = 6;

// An hour of six ADXRS300-like gyros on a 0.25 Hz swing, written once as CSV.
const QString& hourFile() {
    static const QString path = [] {
        const GyroArrayModel array = GyroArrayModel::identical(kGyros, kFsHz, 6.2, 100.0);
        SimulationSpec spec{array, RateProfile::sine(40.0, 0.25), kDurationS, 11, {}};
        const Recording recording = simulateArray(spec);
        const QString file = QDir::temp().filePath(QStringLiteral("vgyro_gui_bench_hour.csv"));
        writeRecordingCsv(file.toStdString(), recording, noiseHeaderLines(array));
        return file;
    }();
    return path;
}

// Longest gap between ticks of a 1 ms timer on the GUI thread while it runs.
class EventLoopMonitor {
public:
    EventLoopMonitor() {
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            maxGapMs_ = std::max(maxGapMs_, static_cast<double>(clock_.nsecsElapsed()) * 1e-6);
            clock_.restart();
        });
        timer_.setTimerType(Qt::PreciseTimer);
        clock_.start();
        timer_.start(1);
    }
    double maxGapMs() const { return maxGapMs_; }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    double maxGapMs_ = 0.0;
};

// Runs the event loop until the window shows a result and is idle.
void waitForPicture(ui::MainWindow& window) {
    QEventLoop loop;
    QObject::connect(&window, &ui::MainWindow::resultShown, &loop, [&] {
        if (!window.isBusy()) {
            loop.quit();
        }
    });
    QObject::connect(&window, &ui::MainWindow::loadFailed, &loop, &QEventLoop::quit);
    loop.exec();
}

// As waitForPicture, then the repaint the result asked for (posted, so it would otherwise
// happen after the clock stops, in the next step's time).
void waitForPaintedPicture(ui::MainWindow& window) {
    waitForPicture(window);
    QCoreApplication::sendPostedEvents(&window, QEvent::UpdateRequest);
}

// The main window on the hour file, its first picture shown.
void openHour(ui::MainWindow& window) {
    window.resize(1600, 1000);
    window.show();
    window.openFile(hourFile());
    waitForPaintedPicture(window);
}

void BM_OpenFileToFirstPicture(benchmark::State& state) {
    const QString file = hourFile();
    double worstBlockMs = 0.0;
    for (auto _ : state) {
        ui::MainWindow window;
        window.resize(1600, 1000);
        window.show();
        // The window's first exposure (tens of milliseconds of layout and painting) is not
        // part of opening a file.
        if (!QTest::qWaitForWindowExposed(&window)) {
            state.SkipWithError("the window was never exposed");
            return;
        }
        EventLoopMonitor monitor;
        QElapsedTimer clock;
        clock.start();
        window.openFile(file);
        waitForPicture(window);
        state.SetIterationTime(static_cast<double>(clock.nsecsElapsed()) * 1e-9);
        worstBlockMs = std::max(worstBlockMs, monitor.maxGapMs());
    }
    state.counters["gui_max_block_ms"] = worstBlockMs;
    state.counters["samples"] = kFsHz * kDurationS;
}
BENCHMARK(BM_OpenFileToFirstPicture)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// CPU time of every thread of the process so far [ms]: on a shared machine the wall time
// waits for other programs, this does not.
double processCpuMs() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto ms = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) * 1e-3;
    };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// CPU time of the calling thread so far [ms].
double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// What the slider steps of one benchmark cost.
struct StepCosts {
    double worstBlockMs = 0.0;
    double processCpuMs = 0.0;
    double guiCpuMs = 0.0;
    int steps = 0;

    void report(benchmark::State& state) const {
        const auto perStep = [this](double ms) { return ms / static_cast<double>(steps); };
        state.counters["gui_max_block_ms"] = worstBlockMs;
        // GUI thread, fusion worker and its helper threads, per step.
        state.counters["process_cpu_ms"] = perStep(processCpuMs);
        state.counters["gui_cpu_ms"] = perStep(guiCpuMs);
        // Every other thread: the fusion worker and the threads it starts.
        state.counters["worker_cpu_ms"] = perStep(processCpuMs - guiCpuMs);
    }
};

// Moves the slider by `ticks` and waits for the repainted picture; adds the step's GUI-thread
// block and CPU time to costs and returns its wall time [s].
double stepSlider(QSlider& slider, ui::MainWindow& window, int ticks, StepCosts& costs) {
    EventLoopMonitor monitor;
    const double cpuBefore = processCpuMs();
    const double guiCpuBefore = threadCpuMs();
    QElapsedTimer clock;
    clock.start();
    slider.setValue(slider.value() + ticks);
    waitForPaintedPicture(window);
    const double wallS = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    costs.guiCpuMs += threadCpuMs() - guiCpuBefore;
    costs.processCpuMs += processCpuMs() - cpuBefore;
    costs.worstBlockMs = std::max(costs.worstBlockMs, monitor.maxGapMs());
    ++costs.steps;
    return wallS;
}

void BM_SliderStepToUpdatedPicture(benchmark::State& state) {
    ui::MainWindow window;
    openHour(window);
    auto* slider = window.filterPanel()->findChild<QSlider*>();
    const std::uint64_t runsBefore = window.fusionRunCount();
    StepCosts costs;
    double workerMs = 0.0;
    int step = 0;
    for (auto _ : state) {
        // A tenth of a decade up and a little less down around q_omega = 1e4, as a drag does:
        // every position is new (nothing cached), and the filter's work stays that of 1e4.
        state.SetIterationTime(stepSlider(*slider, window, step++ % 2 == 0 ? 10 : -9, costs));
        workerMs += window.lastResult()->elapsedMs;
    }
    costs.report(state);
    // The fusion worker's wall time per step (filters, statistics, summaries, Bode curves).
    state.counters["worker_ms"] = workerMs / static_cast<double>(step);
    state.counters["filter_runs_per_step"] =
        static_cast<double>(window.fusionRunCount() - runsBefore) / static_cast<double>(step);
}
BENCHMARK(BM_SliderStepToUpdatedPicture)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

void BM_SliderStepBackToCachedQOmega(benchmark::State& state) {
    ui::MainWindow window;
    openHour(window);
    auto* slider = window.filterPanel()->findChild<QSlider*>();
    StepCosts untimed;
    (void)stepSlider(*slider, window, 10, untimed); // the second position, computed, untimed
    const std::uint64_t runsBefore = window.fusionRunCount();
    StepCosts costs;
    int step = 0;
    for (auto _ : state) {
        // Back and forth between the two positions just computed.
        state.SetIterationTime(stepSlider(*slider, window, step++ % 2 == 0 ? -10 : 10, costs));
    }
    costs.report(state);
    state.counters["filter_runs_per_step"] =
        static_cast<double>(window.fusionRunCount() - runsBefore) / static_cast<double>(step);
}
BENCHMARK(BM_SliderStepBackToCachedQOmega)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

void BM_TuningTabToBestQOmega(benchmark::State& state) {
    ui::MainWindow window;
    openHour(window);
    ui::TuningView* tuning = window.tuningView();
    double worstBlockMs = 0.0;
    int run = 0;
    for (auto _ : state) {
        EventLoopMonitor monitor;
        QEventLoop loop;
        QObject::connect(tuning, &ui::TuningView::computed, &loop, &QEventLoop::quit);
        QElapsedTimer clock;
        clock.start();
        // The first run by showing the tab, then by switching the criterion: each a new tuning.
        if (run++ == 0) {
            window.showTab(QStringLiteral("tuning"));
        } else {
            tuning->setErrorCriterion(run % 2 == 0 ? TuningCriterion::ErrorRms
                                                   : TuningCriterion::ErrorStd);
        }
        loop.exec();
        state.SetIterationTime(static_cast<double>(clock.nsecsElapsed()) * 1e-9);
        worstBlockMs = std::max(worstBlockMs, monitor.maxGapMs());
        if (!tuning->tuning()) {
            state.SkipWithError("no tuning");
            return;
        }
    }
    state.counters["gui_max_block_ms"] = worstBlockMs;
    state.counters["filter_runs"] =
        static_cast<double>(tuning->tuning()->grid.size() + tuning->tuning()->refinement.size());
}
BENCHMARK(BM_TuningTabToBestQOmega)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

int main(int argc, char** argv) {
    return vgyro::bench::runWindowBenchmarks(argc, argv);
}
