// Replot time of the time plots offscreen: one hour at 200 Hz (720,000 samples) per curve,
// drawn through the SeriesView adapter with per-pixel min/max decimation, on a 1200 x 500
// plot, whole hour or zoomed to 10 s; and, for comparison, the same curve in a plain QwtPlotCurve
// without decimation.
#include "core/sim/array_simulator.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_plot.hpp"

#include <QApplication>
#include <QPixmap>
#include <benchmark/benchmark.h>
#include <memory>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <vector>

namespace {

using namespace vgyro;

constexpr double kFsHz = 200.0;
constexpr double kDurationS = 3600.0;
constexpr int kGyros = 6;

// Widgets need an application; the benchmarks run headless unless told otherwise.
void ensureApplication() {
    static int argc = 1;
    static char name[] = "vgyro_plots_bench";
    static char* argv[] = {name, nullptr};
    if (QApplication::instance() == nullptr) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        static QApplication application(argc, argv);
    }
}

// One hour of six gyros at 200 Hz swinging 40 deg at 0.25 Hz, shared by the benchmarks.
std::shared_ptr<const Recording> hourOfSixGyros() {
    static const auto recording = std::make_shared<const Recording>(
        simulateArray({GyroArrayModel::identical(kGyros, kFsHz, 6.2, 100.0),
                       RateProfile::swingFromAngle(40.0, 0.25),
                       kDurationS,
                       1,
                       {}}));
    return recording;
}

vgyro::SeriesView gyroView(const std::shared_ptr<const Recording>& recording, int gyro) {
    return {recording, recording->timeS.ref(), recording->ratesDps.data() + gyro,
            recording->sampleCount(), recording->ratesDps.rows()};
}

// replot() invalidates the canvas' backing store; grab() then paints every item into it
// (an offscreen window is never exposed, so the repaint itself would be skipped).
void runReplots(benchmark::State& state, QwtPlot& plot) {
    plot.resize(1200, 500);
    plot.replot();
    if (auto* timePlot = qobject_cast<ui::TimePlot*>(&plot); timePlot && state.range(1) > 0) {
        timePlot->setTimeRange(1000.0, 1000.0 + static_cast<double>(state.range(1)));
    }
    for (auto _ : state) {
        plot.replot();
        const QPixmap canvas = plot.canvas()->grab();
        benchmark::DoNotOptimize(canvas.cacheKey());
    }
}

void BM_TimePlotReplot(benchmark::State& state) {
    ensureApplication();
    const auto recording = hourOfSixGyros();
    ui::TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
    std::vector<ui::TimeCurve> curves;
    for (int g = 0; g < state.range(0); ++g) {
        curves.push_back({QStringLiteral("gyro%1").arg(g + 1), gyroView(recording, g),
                          ui::PlotStyle::channelColor(g), 1.0, true, nullptr});
    }
    plot.setCurves(curves);
    runReplots(state, plot);
    state.counters["samples"] = static_cast<double>(recording->sampleCount() * state.range(0));
}
// Arguments: curves, visible span [s] (0: the whole hour).
BENCHMARK(BM_TimePlotReplot)
    ->ArgNames({"curves", "span_s"})
    ->Args({1, 0})
    ->Args({kGyros, 0})
    ->Args({kGyros, 10})
    ->Unit(benchmark::kMillisecond);

// The same single curve without FilterPointsAggressive: what the decimation saves.
void BM_UndecimatedCurveReplot(benchmark::State& state) {
    ensureApplication();
    const auto recording = hourOfSixGyros();
    QwtPlot plot;
    ui::PlotStyle::apply(plot);
    auto* curve = new QwtPlotCurve(QStringLiteral("gyro1"));
    const Eigen::VectorXd rate = recording->ratesDps.row(0).transpose();
    const Eigen::VectorXd timeS = recording->timeS.values(); // raw samples are arrays
    curve->setRawSamples(timeS.data(), rate.data(), static_cast<int>(recording->sampleCount()));
    curve->attach(&plot);
    runReplots(state, plot);
}
BENCHMARK(BM_UndecimatedCurveReplot)
    ->ArgNames({"curves", "span_s"})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

} // namespace
