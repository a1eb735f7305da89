// Live-stream parsing throughput: 10 minutes of 1 kHz frames of 16 gyros (600,000 frames),
// binary int16 with CRC-16 and ASCII lines, fed in the chunk sizes a serial port delivers
// (argument: bytes per feed) into a block that the consumer empties after every feed.

#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_parser.hpp"

#include <benchmark/benchmark.h>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr int kFrames = 600000; // 10 min at 1 kHz
constexpr int kGyros = 16;
constexpr double kFsHz = 1000.0;

const std::string kBinarySpec =
    "binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01";
const std::string kAsciiSpec = "ascii:gyros=16,sep=comma,counter,time,scale=1";

// Rates around a 40 deg/s turntable with noise; ASCII with 6 significant digits as a
// board's firmware would print them.
std::vector<std::uint8_t> encodeStream(const std::string& spec) {
    std::mt19937_64 random(42);
    std::normal_distribution<double> noise(0.0, 1.5);
    vgyro::FrameEncoderOptions options;
    options.significantDigits = 6;
    const vgyro::FrameEncoder encoder(vgyro::FrameFormat::parse(spec), options);
    std::vector<std::uint8_t> bytes;
    std::vector<double> ratesDps(kGyros);
    for (int k = 0; k < kFrames; ++k) {
        for (double& rate : ratesDps) {
            rate = 40.0 + noise(random);
        }
        encoder.append({ratesDps, static_cast<std::uint64_t>(k), k / kFsHz, 0.0}, bytes);
    }
    return bytes;
}

void parseStream(benchmark::State& state, const std::string& spec) {
    const std::vector<std::uint8_t> bytes = encodeStream(spec);
    const auto chunkBytes = static_cast<std::size_t>(state.range(0));
    vgyro::SampleBlock block;
    for (auto _ : state) {
        vgyro::FrameParser parser(vgyro::FrameFormat::parse(spec));
        std::uint64_t samples = 0;
        for (std::size_t offset = 0; offset < bytes.size(); offset += chunkBytes) {
            const std::size_t size = std::min(chunkBytes, bytes.size() - offset);
            parser.feed(std::span(bytes.data() + offset, size), block);
            samples += static_cast<std::uint64_t>(block.sampleCount());
            benchmark::DoNotOptimize(block.ratesDpsValues.data());
            block.clear();
        }
        parser.finish(block);
        const vgyro::FrameParserStats& stats = parser.stats();
        if (samples != kFrames || stats.framesOk != kFrames || stats.droppedSamples != 0 ||
            stats.badFrames != 0 || stats.checksumFailures != 0) {
            state.SkipWithError("samples lost or frames rejected");
            return;
        }
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(kFrames),
                                                    benchmark::Counter::kIsIterationInvariantRate);
    state.counters["stream_MB"] = static_cast<double>(bytes.size()) / 1e6;
}

void BM_ParseBinaryInt16Crc16(benchmark::State& state) {
    parseStream(state, kBinarySpec);
}
BENCHMARK(BM_ParseBinaryInt16Crc16)->Arg(64)->Arg(4096)->Unit(benchmark::kMillisecond);

void BM_ParseAscii(benchmark::State& state) {
    parseStream(state, kAsciiSpec);
}
BENCHMARK(BM_ParseAscii)->Arg(64)->Arg(4096)->Unit(benchmark::kMillisecond);

} // namespace
