// Issue 4's live-mode target on the real main window, offscreen: a board of 16 gyros at
// 1 kHz (binary int16 frames with counter, reference and CRC-16) replayed from a raw capture
// at real-time speed through the live panel's path (ReplayLiveSource -> LiveFusion -> plots
// and statistics). Counters:
//   gui_cpu_pct      CPU time of the GUI thread (CLOCK_THREAD_CPUTIME_ID) over wall time [%]
//   process_cpu_pct  CPU time of the whole process over wall time [%] (all threads)
//   lost             samples written to the capture and not received by the live filters
//   frames_per_s     repaints of the fused plot's canvas per second of wall time
//   stats_per_s      statistics tables shown per second of wall time
//   max_late_ms      worst lateness of a 5 ms timer on the GUI thread (event-loop latency)
//   p99_late_ms      99th percentile of that lateness
//   canvas_w_px, canvas_h_px  size of the fused plot's canvas (the drawing cost grows with it)
// Wall time is the replay's (UseManualTime): about the stream's duration.
#include "bench/qt_benchmark_main.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "core/stream/frame_encoder.hpp"
#include "ui/fusion/live_fusion.hpp"
#include "ui/live/replay_live_source.hpp"
#include "ui/main_window.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/views/time_series_view.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <ctime>
#include <fstream>
#include <qwt_plot_canvas.h>
#include <vector>

namespace {

using namespace vgyro;

constexpr int kGyros = 16;
constexpr double kFsHz = 1000.0;
const char* const kSpec = "binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,reference,"
                          "checksum=crc16,scale=0.01";

// durationS of a simulated ADXRS300-like array on a 0.5 Hz swing of 40 deg/s, as the board
// would send it; written once per duration.
QString captureFile(const QTemporaryDir& dir, double durationS) {
    const QString file = dir.filePath(QStringLiteral("board-%1s.bin").arg(durationS));
    const GyroArrayModel array = GyroArrayModel::identical(kGyros, kFsHz, 6.2, 100.0);
    const Recording recording =
        simulateArray({array, RateProfile::sine(40.0, 0.5), durationS, 7, {}});
    const FrameEncoder encoder(FrameFormat::parse(kSpec));
    std::vector<std::uint8_t> bytes;
    std::vector<double> rates(kGyros);
    for (Eigen::Index k = 0; k < recording.sampleCount(); ++k) {
        for (int i = 0; i < kGyros; ++i) {
            rates[static_cast<std::size_t>(i)] = recording.ratesDps(i, k);
        }
        encoder.append({rates, static_cast<std::uint64_t>(k), 0.0, (*recording.referenceDps)(k)},
                       bytes);
    }
    std::ofstream out(file.toStdString(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    return file;
}

double threadCpuS() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double processCpuS() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// How late a 5 ms timer on the GUI thread fires: the event loop's latency.
class LatenessMonitor {
public:
    static constexpr double kPeriodMs = 5.0;
    LatenessMonitor() {
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            latenessMs_.push_back(
                std::max(0.0, static_cast<double>(clock_.nsecsElapsed()) * 1e-6 - kPeriodMs));
            clock_.restart();
        });
        timer_.setTimerType(Qt::PreciseTimer);
        clock_.start();
        timer_.start(static_cast<int>(kPeriodMs));
    }
    double quantileMs(double q) {
        if (latenessMs_.empty()) {
            return 0.0;
        }
        std::sort(latenessMs_.begin(), latenessMs_.end());
        return latenessMs_[static_cast<std::size_t>(q *
                                                    static_cast<double>(latenessMs_.size() - 1))];
    }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    std::vector<double> latenessMs_;
};

// Counts the paint events a widget receives.
class PaintCounter : public QObject {
public:
    explicit PaintCounter(QWidget* widget) { widget->installEventFilter(this); }
    int count() const { return count_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        count_ += event->type() == QEvent::Paint ? 1 : 0;
        return QObject::eventFilter(watched, event);
    }

private:
    int count_ = 0;
};

void BM_LiveWindow16Gyros1kHz(benchmark::State& state) {
    const auto durationS = static_cast<double>(state.range(0));
    const QTemporaryDir dir;
    ui::ReplaySettings settings;
    settings.filePath = captureFile(dir, durationS);
    settings.kind = ui::ReplaySettings::FileKind::RawCapture;
    settings.frameFormat = FrameFormat::parse(kSpec);
    settings.nominalFsHz = kFsHz;
    settings.speed = 1.0;
    const auto sentSamples = static_cast<std::uint64_t>(std::llround(durationS * kFsHz));
    for (auto _ : state) {
        ui::MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QApplication::processEvents();
        auto source = std::make_shared<ui::ReplayLiveSource>(settings);
        const PaintCounter frames(window.timeView()->fusedPlot()->canvas());
        int statistics = 0;
        QObject::connect(&window, &ui::MainWindow::liveStatisticsShown, [&] { ++statistics; });
        LatenessMonitor lateness;
        QElapsedTimer wall;
        wall.start();
        const double cpu0 = threadCpuS();
        const double process0 = processCpuS();
        window.startLive(source);
        source->start();
        // Until the replay has ended and the filters have every sample (or a generous limit).
        QEventLoop loop;
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, [&] {
            const bool ended = source->state() == ui::LiveSource::State::Finished ||
                               source->state() == ui::LiveSource::State::Failed;
            if ((ended && window.liveFusion()->samplesReceived() >= sentSamples) ||
                wall.elapsed() > static_cast<qint64>(durationS * 1000.0) + 20000) {
                loop.quit();
            }
        });
        poll.start(50);
        loop.exec();
        const double wallS = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
        const double cpuS = threadCpuS() - cpu0;
        const double processS = processCpuS() - process0;
        state.SetIterationTime(wallS);
        if (source->state() == ui::LiveSource::State::Failed) {
            state.SkipWithError(source->stateMessage().toStdString().c_str());
        }
        const std::uint64_t received = window.liveFusion()->samplesReceived();
        const ui::LiveCounters counters = source->counters();
        state.counters["gui_cpu_pct"] = 100.0 * cpuS / wallS;
        state.counters["process_cpu_pct"] = 100.0 * processS / wallS;
        state.counters["lost"] = static_cast<double>(sentSamples - std::min(received, sentSamples));
        state.counters["bad_frames"] =
            static_cast<double>(counters.badFrames + counters.checksumFailures);
        state.counters["discarded"] =
            static_cast<double>(counters.droppedSamples + counters.discardedSamples);
        state.counters["frames_per_s"] = frames.count() / wallS;
        state.counters["stats_per_s"] = statistics / wallS;
        state.counters["max_late_ms"] = lateness.quantileMs(1.0);
        state.counters["p99_late_ms"] = lateness.quantileMs(0.99);
        const QWidget* canvas = window.timeView()->fusedPlot()->canvas();
        state.counters["canvas_w_px"] = canvas->width();
        state.counters["canvas_h_px"] = canvas->height();
        window.stopLive();
        source->stop();
    }
}
BENCHMARK(BM_LiveWindow16Gyros1kHz)
    ->Arg(25) // seconds of stream
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char** argv) {
    return vgyro::bench::runWindowBenchmarks(argc, argv);
}
