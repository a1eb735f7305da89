// The live pipeline at the board's rate: 1 kHz frames of 16 gyros (binary int16, 16-bit
// counter, CRC-16). (1) Ten minutes of stream replayed from a raw byte capture as fast as
// possible: every sample must arrive. (2) A paced run over a pseudo-terminal, frames written
// one per millisecond: latency from the write of a frame to its sample being available from
// takeBlocks(), p50/p99/max [ms], and the samples lost.

#include "bench/qt_benchmark_main.hpp"
#include "core/stream/frame_encoder.hpp"
#include "tests/ui/pty_pair.hpp"
#include "ui/live/replay_live_source.hpp"
#include "ui/live/serial_live_source.hpp"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <algorithm>
#include <atomic>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using vgyro::LiveBlock;
using vgyro::ui::LiveSource;

constexpr int kGyros = 16;
constexpr double kFsHz = 1000.0;
constexpr std::uint64_t kReplaySamples = 600000; // 10 min at 1 kHz
const char* const kSpec =
    "binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01";

vgyro::FrameFormat benchFormat() {
    return vgyro::FrameFormat::parse(kSpec);
}

// Frame k: gyro i reads a slow sine plus a per-gyro offset, in whole counts.
void appendFrame(const vgyro::FrameEncoder& encoder, std::uint64_t k,
                 std::vector<std::uint8_t>& out) {
    std::array<double, kGyros> rates{};
    for (int i = 0; i < kGyros; ++i) {
        const double dps = 50.0 * std::sin(static_cast<double>(k) * 1e-3) + i;
        rates[static_cast<std::size_t>(i)] = std::round(dps * 100.0) / 100.0;
    }
    vgyro::StreamSample sample;
    sample.ratesDps = rates;
    sample.counter = k;
    encoder.append(sample, out);
}

// The 10-minute capture, written once.
const QString& captureFile() {
    static QTemporaryDir dir;
    static const QString path = [] {
        const QString file = dir.filePath(QStringLiteral("ten-minutes.bin"));
        const vgyro::FrameEncoder encoder(benchFormat());
        std::vector<std::uint8_t> bytes;
        for (std::uint64_t k = 0; k < kReplaySamples; ++k) {
            appendFrame(encoder, k, bytes);
        }
        std::ofstream out(file.toStdString(), std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
        return file;
    }();
    return path;
}

void BM_ReplayTenMinutesRawCapture(benchmark::State& state) {
    vgyro::ui::ReplaySettings settings;
    settings.filePath = captureFile();
    settings.frameFormat = benchFormat();
    settings.nominalFsHz = kFsHz;
    settings.speed = 0.0;
    std::uint64_t received = 0;
    vgyro::ui::LiveCounters counters;
    for (auto _ : state) {
        vgyro::ui::ReplayLiveSource source(settings);
        received = 0;
        source.start();
        for (;;) {
            const bool ended = source.state() == LiveSource::State::Finished ||
                               source.state() == LiveSource::State::Failed;
            for (const LiveBlock& block : source.takeBlocks()) {
                received += static_cast<std::uint64_t>(block.sampleCount());
                benchmark::DoNotOptimize(block.ratesDps.data());
            }
            if (ended) {
                break;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        counters = source.counters();
        if (source.state() != LiveSource::State::Finished) {
            state.SkipWithError(source.stateMessage().toStdString().c_str());
        }
    }
    state.counters["samples"] = static_cast<double>(received);
    state.counters["lost"] = static_cast<double>(kReplaySamples - received);
    state.counters["dropped"] = static_cast<double>(counters.droppedSamples);
    state.counters["bad_frames"] =
        static_cast<double>(counters.badFrames + counters.checksumFailures);
    state.counters["samples_per_s"] =
        benchmark::Counter(static_cast<double>(received) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
    // Recorded seconds replayed per second.
    state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(received) / kFsHz *
                                                           static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate);
    state.SetBytesProcessed(static_cast<std::int64_t>(counters.bytes) * state.iterations());
}
BENCHMARK(BM_ReplayTenMinutesRawCapture)->Unit(benchmark::kMillisecond)->UseRealTime();

// A writer thread plays the board: frame k is written at start + k ms.
void BM_SerialPtyLatency(benchmark::State& state) {
    const auto durationS = static_cast<std::uint64_t>(state.range(0));
    const std::uint64_t frames = durationS * static_cast<std::uint64_t>(kFsHz);
    std::vector<double> latenciesMs;
    std::uint64_t received = 0;
    for (auto _ : state) {
        vgyro::test::PtyPair pty;
        vgyro::ui::SerialSettings settings;
        settings.portName = QString::fromStdString(pty.slavePath());
        settings.baudRateBd = 921600;
        settings.frameFormat = benchFormat();
        settings.nominalFsHz = kFsHz;
        vgyro::ui::SerialLiveSource source(settings);
        source.start();
        while (source.state() != LiveSource::State::Running) {
            if (source.state() == LiveSource::State::Failed) {
                state.SkipWithError(source.stateMessage().toStdString().c_str());
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        // Nanoseconds since the clock's epoch; atomic because the only synchronisation
        // between the board thread and this one is the pty itself.
        std::vector<std::atomic<std::int64_t>> writtenAtNs(frames);
        std::thread board([&] {
            const vgyro::FrameEncoder encoder(benchFormat());
            std::vector<std::uint8_t> frame;
            const Clock::time_point start = Clock::now();
            for (std::uint64_t k = 0; k < frames; ++k) {
                frame.clear();
                appendFrame(encoder, k, frame);
                std::this_thread::sleep_until(start + std::chrono::milliseconds(k));
                writtenAtNs[k].store(Clock::now().time_since_epoch().count(),
                                     std::memory_order_release);
                pty.write(frame);
            }
        });
        latenciesMs.clear();
        latenciesMs.reserve(frames);
        received = 0;
        const Clock::time_point deadline = Clock::now() + std::chrono::seconds(durationS + 5);
        while (received < frames && Clock::now() < deadline) {
            std::vector<LiveBlock> blocks = source.takeBlocks();
            const Clock::time_point takenAt = Clock::now();
            for (const LiveBlock& block : blocks) {
                for (const std::uint64_t k : block.sampleIndex) {
                    const Clock::time_point writtenAt(
                        Clock::duration(writtenAtNs[k].load(std::memory_order_acquire)));
                    latenciesMs.push_back(
                        std::chrono::duration<double, std::milli>(takenAt - writtenAt).count());
                }
                received += static_cast<std::uint64_t>(block.sampleCount());
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        board.join();
    }
    std::sort(latenciesMs.begin(), latenciesMs.end());
    const auto quantile = [&](double q) {
        if (latenciesMs.empty()) {
            return std::nan("");
        }
        const auto index =
            static_cast<std::size_t>(q * static_cast<double>(latenciesMs.size() - 1));
        return latenciesMs[index];
    };
    state.counters["samples"] = static_cast<double>(received);
    state.counters["lost"] = static_cast<double>(frames - received);
    state.counters["p50_ms"] = quantile(0.50);
    state.counters["p99_ms"] = quantile(0.99);
    state.counters["max_ms"] = latenciesMs.empty() ? std::nan("") : latenciesMs.back();
}
BENCHMARK(BM_SerialPtyLatency)
    ->Arg(20) // seconds of stream
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    // The sources' threads run Qt event loops: they need an application.
    return vgyro::bench::runBenchmarksIn<QCoreApplication>(argc, argv);
}
