// CSV throughput: parsing (from memory and from a file) and writing a 720,000-row file (one
// hour at 200 Hz, time + 6 gyros).

#include "core/io/csv_reader.hpp"
#include "core/io/csv_writer.hpp"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <streambuf>
#include <string>

namespace {

constexpr int kRows = 720000;
constexpr int kGyros = 6;
constexpr double kFsHz = 200.0;

// Numbers as a data logger prints them: time with 3 decimals, rates with 9.
const std::string& csvText() {
    static const std::string text = [] {
        std::mt19937_64 random(42);
        std::normal_distribution<double> noise(0.0, 1.5);
        std::string csv = "time_s,gyro1_dps,gyro2_dps,gyro3_dps,gyro4_dps,gyro5_dps,gyro6_dps\n";
        csv.reserve(static_cast<std::size_t>(kRows) * 80);
        char field[32];
        for (int k = 0; k < kRows; ++k) {
            std::snprintf(field, sizeof field, "%.3f", static_cast<double>(k) / kFsHz);
            csv += field;
            for (int i = 0; i < kGyros; ++i) {
                std::snprintf(field, sizeof field, ",%.9f", 40.0 + noise(random));
                csv += field;
            }
            csv += '\n';
        }
        return csv;
    }();
    return text;
}

void BM_ParseCsv(benchmark::State& state) {
    const std::string& text = csvText();
    for (auto _ : state) {
        auto result = vgyro::parseCsv(text, "bench", {});
        benchmark::DoNotOptimize(result.recording.ratesDps.data());
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseCsv)->Unit(benchmark::kMillisecond);

// The same text from a file on disk (in the page cache after writing it): readCsvFile's
// two passes over 8 MB blocks.
void BM_ReadCsvFile(benchmark::State& state) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "vgyro_csv_read_bench.csv").string();
    std::ofstream(path, std::ios::binary) << csvText();
    for (auto _ : state) {
        auto result = vgyro::readCsvFile(path, {});
        benchmark::DoNotOptimize(result.recording.ratesDps.data());
    }
    state.SetBytesProcessed(state.iterations() *
                            static_cast<std::int64_t>(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
}
BENCHMARK(BM_ReadCsvFile)->Unit(benchmark::kMillisecond);

const vgyro::Recording& recording() {
    static const vgyro::Recording parsed = vgyro::parseCsv(csvText(), "bench", {}).recording;
    return parsed;
}

// Counts what it is given and keeps nothing, to time formatting alone.
class CountingBuffer : public std::streambuf {
public:
    std::int64_t bytes = 0;

protected:
    int_type overflow(int_type ch) override {
        ++bytes;
        return traits_type::not_eof(ch);
    }
    std::streamsize xsputn(const char*, std::streamsize count) override {
        bytes += count;
        return count;
    }
};

void BM_FormatCsv(benchmark::State& state) {
    const vgyro::Recording& rec = recording();
    std::vector<vgyro::CsvColumn> columns;
    const Eigen::VectorXd timeS = rec.timeS.values(); // a column views an array
    columns.emplace_back("time_s", timeS);
    for (Eigen::Index i = 0; i < rec.ratesDps.rows(); ++i) {
        columns.emplace_back("gyro_dps", rec.ratesDps, i);
    }
    CountingBuffer buffer;
    std::ostream out(&buffer);
    for (auto _ : state) {
        vgyro::writeColumnsCsv(out, {}, columns);
    }
    state.SetBytesProcessed(buffer.bytes);
}
BENCHMARK(BM_FormatCsv)->Unit(benchmark::kMillisecond);

void BM_WriteCsvFile(benchmark::State& state) {
    const vgyro::Recording& rec = recording();
    const std::string path =
        (std::filesystem::temp_directory_path() / "vgyro_csv_bench.csv").string();
    for (auto _ : state) {
        vgyro::writeRecordingCsv(path, rec, {});
    }
    state.SetBytesProcessed(state.iterations() *
                            static_cast<std::int64_t>(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
}
BENCHMARK(BM_WriteCsvFile)->Unit(benchmark::kMillisecond);

} // namespace
