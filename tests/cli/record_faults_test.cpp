// vgyro-cli record end to end over a pseudo-terminal, one serial fault per test: the test is
// the board, writes good frames and the fault into the master side, waits until the raw
// capture holds every byte, then unplugs. The counts record prints (bad frames, checksum
// failures, bytes skipped, dropped samples, board resets) are derived here from what was
// injected, and every good frame must be in the decoded CSV, in order, with its values.

#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_format.hpp"
#include "tests/ui/pty_pair.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

namespace vgyro {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

const std::string kBinarySpec =
    "binary:gyros=2,type=int16,order=le,sync=AA55,counter=16,checksum=crc16";
constexpr std::size_t kFrameBytes = 2 + 2 + 2 * 2 + 2; // sync, counter, 2 x int16, CRC-16

// Gyro 1 of the frame with counter value c reads c % 20000 deg/s, gyro 2 its negative.
double gyro1Of(std::uint64_t counter) {
    return static_cast<double>(counter % 20000);
}

void appendFrame(const FrameEncoder& encoder, std::uint64_t counter, Bytes& bytes) {
    const std::vector<double> rates{gyro1Of(counter), -gyro1Of(counter)};
    encoder.append({rates, counter, 0.0, 0.0}, bytes);
}

// Whether the sync AA 55 starts anywhere in bytes[from, to).
bool syncIn(const Bytes& bytes, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i + 1 < to && i + 1 < bytes.size(); ++i) {
        if (bytes[i] == 0xAA && bytes[i + 1] == 0x55) {
            return true;
        }
    }
    return false;
}

// The counts of record's "frames: ..." line.
struct Counts {
    std::uint64_t ok = 0, bad = 0, checksum = 0, overlong = 0, skipped = 0, dropped = 0,
                  restarts = 0, resets = 0;
};

struct RecordOutcome {
    std::string output;
    Counts counts;
    std::vector<std::string> csvLines; // data and "# segment" lines after the header
    int exitCode = -1;
};

// Runs vgyro-cli record on a pty, feeds it with `write`, waits until the raw capture holds
// `expectedRawBytes`, unplugs, and collects what record printed and wrote.
template <typename Write>
RecordOutcome recordOverPty(const std::string& spec, std::size_t expectedRawBytes, Write write) {
    test::PtyPair pty;
    const fs::path folder =
        fs::temp_directory_path() /
        ("vgyro_record_faults_" + std::to_string(::getpid()) + "_" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(folder);
    int out[2];
    EXPECT_EQ(::pipe(out), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, out[1], 2);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<std::string> args{VGYRO_CLI,  "record", "--port", pty.slavePath(),
                                  "--format", spec,     "-o",     folder.string()};
    std::vector<char*> argv;
    for (std::string& arg : args) {
        argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    pid_t pid = -1;
    EXPECT_EQ(::posix_spawn(&pid, VGYRO_CLI, &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);

    // The CSV exists once the port is open and in raw mode.
    const auto find = [&folder](const char* extension) {
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (entry.path().extension() == extension) {
                return entry.path();
            }
        }
        return fs::path();
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (find(".csv").empty() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    write(pty);
    // Flushed at least every second: wait for every byte, then unplug.
    const fs::path raw = find(".bin");
    while (!raw.empty() && fs::file_size(raw) < expectedRawBytes &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(raw.empty() ? 0 : fs::file_size(raw), expectedRawBytes);
    pty.closeMaster();

    RecordOutcome outcome;
    std::array<char, 4096> chunk{};
    for (ssize_t n = 0; (n = ::read(out[0], chunk.data(), chunk.size())) > 0;) {
        outcome.output.append(chunk.data(), static_cast<std::size_t>(n));
    }
    ::close(out[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    outcome.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // "frames: N frames ok, N bad, ..." as describeParserStats writes it.
    const std::size_t framesAt = outcome.output.find("frames: ");
    std::array<unsigned long long, 8> n{};
    const int read =
        framesAt == std::string::npos
            ? 0
            : std::sscanf(outcome.output.c_str() + framesAt,
                          "frames: %llu frames ok, %llu bad, %llu checksum failures, %llu "
                          "overlong lines, %llu bytes skipped, %llu dropped samples, %llu "
                          "counter restarts, %llu board resets",
                          &n[0], &n[1], &n[2], &n[3], &n[4], &n[5], &n[6], &n[7]);
    if (read == 8) {
        outcome.counts = {n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7]};
    } else {
        ADD_FAILURE() << "no frame counts in: " << outcome.output;
    }
    std::ifstream csv(find(".csv"));
    bool inData = false;
    for (std::string line; std::getline(csv, line);) {
        if (inData) {
            outcome.csvLines.push_back(line);
        }
        inData = inData || line.starts_with("time_s,");
    }
    fs::remove_all(folder);
    return outcome;
}

// The gyro 1 column of the CSV's data lines.
std::vector<double> gyro1Column(const std::vector<std::string>& lines) {
    std::vector<double> values;
    for (const std::string& line : lines) {
        if (!line.starts_with('#')) {
            const std::size_t first = line.find(',');
            values.push_back(std::stod(line.substr(first + 1)));
        }
    }
    return values;
}

std::vector<double> gyro1Of(const std::vector<std::uint64_t>& counters) {
    std::vector<double> values;
    for (const std::uint64_t c : counters) {
        values.push_back(gyro1Of(c));
    }
    return values;
}

std::vector<std::uint64_t> range(std::uint64_t first, std::uint64_t count) {
    std::vector<std::uint64_t> values;
    for (std::uint64_t c = first; c < first + count; ++c) {
        values.push_back(c);
    }
    return values;
}

TEST(RecordFaults, RandomBytesBetweenFramesAreSkippedAndCounted) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    std::mt19937 random(12);
    Bytes bytes;
    std::uint64_t garbage = 0;
    for (std::uint64_t c = 0; c < 1000; ++c) {
        appendFrame(encoder, c, bytes);
        // 0 .. 40 random bytes below 0x80 after each frame: never a sync (AA 55).
        const std::size_t count = random() % 41;
        for (std::size_t i = 0; i < count; ++i) {
            bytes.push_back(static_cast<std::uint8_t>(random() % 0x80));
        }
        garbage += count;
    }
    const RecordOutcome run = recordOverPty(kBinarySpec, bytes.size(),
                                            [&](const test::PtyPair& pty) { pty.write(bytes); });
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.counts.ok, 1000U);
    EXPECT_EQ(run.counts.checksum, 0U);
    EXPECT_EQ(run.counts.skipped, garbage);
    EXPECT_EQ(run.counts.dropped, 0U);
    EXPECT_EQ(gyro1Column(run.csvLines), gyro1Of(range(0, 1000)));
}

TEST(RecordFaults, OnePercentOfBytesFlippedCostsTheirFramesOnly) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    constexpr std::uint64_t kFrames = 2000;
    Bytes bytes;
    for (std::uint64_t c = 0; c < kFrames; ++c) {
        appendFrame(encoder, c, bytes);
    }
    // 1 % of the bytes, one per damaged frame, after its sync; a frame whose damaged copy
    // would hold another sync (so the parser would try it too) is passed over.
    std::mt19937 random(34);
    const std::size_t flips = bytes.size() / 100;
    std::vector<bool> damaged(kFrames, false);
    std::size_t done = 0;
    while (done < flips) {
        const std::size_t frame = random() % (kFrames - 1); // the last frame stays whole
        const std::size_t offset = 2 + random() % (kFrameBytes - 2);
        const std::size_t at = frame * kFrameBytes + offset;
        const std::uint8_t before = bytes[at];
        bytes[at] ^= static_cast<std::uint8_t>(1U << (random() % 8));
        if (damaged[frame] ||
            syncIn(bytes, frame * kFrameBytes + 1, (frame + 1) * kFrameBytes + 1)) {
            bytes[at] = before;
            continue;
        }
        damaged[frame] = true;
        ++done;
    }
    std::vector<std::uint64_t> good;
    for (std::uint64_t c = 0; c < kFrames; ++c) {
        if (!damaged[c]) {
            good.push_back(c);
        }
    }
    const RecordOutcome run = recordOverPty(kBinarySpec, bytes.size(),
                                            [&](const test::PtyPair& pty) { pty.write(bytes); });
    // Each damaged frame fails its CRC; its bytes are skipped while the parser finds the
    // next sync; the counter then says one sample is missing.
    EXPECT_EQ(run.counts.ok, kFrames - flips);
    EXPECT_EQ(run.counts.checksum, flips);
    EXPECT_EQ(run.counts.skipped, flips * kFrameBytes);
    EXPECT_EQ(run.counts.dropped, flips);
    EXPECT_EQ(run.counts.bad, 0U);
    EXPECT_EQ(gyro1Column(run.csvLines), gyro1Of(good));
}

TEST(RecordFaults, FramesCutInHalfAndFramesSplitAcrossWrites) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    constexpr std::uint64_t kFrames = 600;
    constexpr std::size_t kHalf = kFrameBytes / 2;
    Bytes bytes;
    std::vector<std::uint64_t> good;
    std::uint64_t cut = 0;
    for (std::uint64_t c = 0; c < kFrames; ++c) {
        Bytes frame;
        appendFrame(encoder, c, frame);
        // Every 50th frame loses its second half (not the last one): the board was cut off
        // mid-frame. A half whose bytes hold a sync is kept whole instead.
        const bool cutHere = c % 50 == 25 && !syncIn(frame, 1, kHalf);
        bytes.insert(bytes.end(), frame.begin(),
                     frame.begin() + static_cast<std::ptrdiff_t>(cutHere ? kHalf : kFrameBytes));
        if (cutHere) {
            ++cut;
        } else {
            good.push_back(c);
        }
    }
    ASSERT_EQ(cut, 12U);
    // Written in pieces of 7 bytes with pauses, so whole frames arrive split across reads too.
    const RecordOutcome run =
        recordOverPty(kBinarySpec, bytes.size(), [&](const test::PtyPair& pty) {
            for (std::size_t at = 0; at < bytes.size(); at += 7) {
                pty.write(
                    std::span(bytes).subspan(at, std::min<std::size_t>(7, bytes.size() - at)));
                if (at % 700 == 0) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
            }
        });
    // A cut frame fails its CRC (its 10 bytes run into the next frame); the parser skips the
    // half and finds the next frame's sync; the counter says one sample is missing.
    EXPECT_EQ(run.counts.ok, kFrames - cut);
    EXPECT_EQ(run.counts.checksum, cut);
    EXPECT_EQ(run.counts.skipped, cut * kHalf);
    EXPECT_EQ(run.counts.dropped, cut);
    EXPECT_EQ(gyro1Column(run.csvLines), gyro1Of(good));
}

TEST(RecordFaults, AMegabyteLineWithoutNewlineIsOneOverlongLine) {
    const std::string spec = "ascii:gyros=2,counter=16";
    const FrameEncoder encoder(FrameFormat::parse(spec));
    Bytes before;
    Bytes after;
    for (std::uint64_t c = 0; c < 100; ++c) {
        appendFrame(encoder, c, before);
        appendFrame(encoder, c + 100, after);
    }
    constexpr std::size_t kLineBytes = 1'000'000;
    const std::size_t total = before.size() + kLineBytes + 1 + after.size();
    const RecordOutcome run = recordOverPty(spec, total, [&](const test::PtyPair& pty) {
        pty.write(before);
        const Bytes line(kLineBytes, 'x');
        pty.write(line);
        pty.write(Bytes{'\n'});
        pty.write(after);
    });
    // The 1,000,000 bytes up to the line break are skipped (the bound is far below them).
    EXPECT_EQ(run.counts.ok, 200U);
    EXPECT_EQ(run.counts.overlong, 1U);
    EXPECT_EQ(run.counts.bad, 0U);
    EXPECT_EQ(run.counts.skipped, kLineBytes);
    EXPECT_EQ(run.counts.dropped, 0U);
    EXPECT_EQ(gyro1Column(run.csvLines), gyro1Of(range(0, 200)));
}

TEST(RecordFaults, ACounterWrapGoesOnAndABoardResetStartsASegment) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    Bytes bytes;
    // 65000 .. 66000: the 16-bit counter wraps after 536 frames and goes on to 464.
    for (std::uint64_t c = 65000; c <= 66000; ++c) {
        appendFrame(encoder, c, bytes);
    }
    // The board resets: 0 .. 299.
    for (std::uint64_t c = 0; c < 300; ++c) {
        appendFrame(encoder, c, bytes);
    }
    const RecordOutcome run = recordOverPty(kBinarySpec, bytes.size(),
                                            [&](const test::PtyPair& pty) { pty.write(bytes); });
    EXPECT_EQ(run.counts.ok, 1301U);
    EXPECT_EQ(run.counts.dropped, 0U); // neither the wrap nor the reset loses a sample
    EXPECT_EQ(run.counts.resets, 1U);
    EXPECT_NE(run.output.find("segments: 2"), std::string::npos) << run.output;
    // The marker stands after the 1001 frames of segment 1.
    ASSERT_GT(run.csvLines.size(), 1001U);
    EXPECT_TRUE(run.csvLines[1001].starts_with("# segment 2: board reset after time_s="))
        << run.csvLines[1001];
    // Every frame in order (the values were made from the counter before the wrap's modulo).
    std::vector<std::uint64_t> counters = range(65000, 1001);
    const std::vector<std::uint64_t> second = range(0, 300);
    counters.insert(counters.end(), second.begin(), second.end());
    EXPECT_EQ(gyro1Column(run.csvLines), gyro1Of(counters));
}

} // namespace
} // namespace vgyro
