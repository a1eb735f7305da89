// vgyro-cli record end to end over a pseudo-terminal, one serial fault per test: the test is
// the board, writes good frames and the fault into the master side, waits until the raw
// capture holds every byte, then unplugs and stops record while it waits for the port. The counts
// record prints (bad frames, checksum failures, bytes skipped, dropped samples, board resets) are
// derived here from what was injected, and every good frame must be in the decoded CSV, in order,
// with its values.

#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_format.hpp"
#include "tests/ui/pty_pair.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <poll.h>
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

// The frames with counters first .. first + count - 1.
Bytes framesOf(const FrameEncoder& encoder, std::uint64_t first, std::uint64_t count) {
    Bytes bytes;
    for (std::uint64_t c = first; c < first + count; ++c) {
        appendFrame(encoder, c, bytes);
    }
    return bytes;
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
    bool csvEndsWithLineBreak = false;
    int exitCode = -1;
};

using Clock = std::chrono::steady_clock;

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// vgyro-cli record running in a new folder, its standard output and error read as they come.
class RecordRun {
public:
    explicit RecordRun(std::vector<std::string> options)
        : folder_(fs::temp_directory_path() /
                  ("vgyro_record_faults_" + std::to_string(::getpid()) + "_" +
                   std::to_string(Clock::now().time_since_epoch().count()))) {
        fs::create_directories(folder_);
        int out[2];
        EXPECT_EQ(::pipe(out), 0);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, out[1], 1);
        posix_spawn_file_actions_adddup2(&actions, out[1], 2);
        posix_spawn_file_actions_addclose(&actions, out[0]);
        std::vector<std::string> args{VGYRO_CLI, "record", "-o", folder_.string()};
        args.insert(args.end(), options.begin(), options.end());
        std::vector<char*> argv;
        for (std::string& arg : args) {
            argv.push_back(arg.data());
        }
        argv.push_back(nullptr);
        EXPECT_EQ(::posix_spawn(&pid_, VGYRO_CLI, &actions, nullptr, argv.data(), environ), 0);
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        output_ = out[0];
        // The CSV exists once the port is open and in raw mode.
        while (csv().empty() && Clock::now() < deadline_) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    ~RecordRun() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        ::close(output_);
        fs::remove_all(folder_);
    }
    RecordRun(const RecordRun&) = delete;
    RecordRun& operator=(const RecordRun&) = delete;

    const fs::path& folder() const { return folder_; }
    fs::path csv() const {
        for (const auto& entry : fs::directory_iterator(folder_)) {
            if (entry.path().extension() == ".csv") {
                return entry.path();
            }
        }
        return {};
    }
    // The raw file of connection 1, 2...: <stem>.bin, <stem>-reopened-1.bin, ...
    fs::path raw(int connection = 1) const {
        fs::path path = csv();
        return path.empty()
                   ? path
                   : path.replace_extension().concat(
                         connection == 1 ? ".bin"
                                         : "-reopened-" + std::to_string(connection - 1) + ".bin");
    }
    // Flushed at least every second: waits until the raw file holds `bytes`.
    void waitForRawBytes(std::size_t bytes, int connection = 1) const {
        const fs::path path = raw(connection);
        const auto size = [&path] { // 0 while the file does not exist
            std::error_code error;
            const std::uintmax_t bytesNow = fs::file_size(path, error);
            return error ? 0 : bytesNow;
        };
        while (size() < bytes && Clock::now() < deadline_) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        EXPECT_EQ(size(), bytes) << path;
    }
    // Reads what record printed until text is in it `times` times; the time it was seen.
    Clock::time_point waitForOutput(const std::string& text, std::size_t times = 1) {
        while (occurrences(text) < times && readSome()) {
        }
        EXPECT_EQ(occurrences(text), times) << output;
        return Clock::now();
    }
    std::size_t occurrences(const std::string& text) const {
        std::size_t count = 0;
        for (std::size_t at = output.find(text); at != std::string::npos;
             at = output.find(text, at + 1)) {
            ++count;
        }
        return count;
    }
    void stop() const { ::kill(pid_, SIGTERM); }
    // Waits for the end and collects what record printed and wrote.
    RecordOutcome finish() {
        while (readSome()) {
        }
        RecordOutcome outcome;
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        outcome.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        outcome.output = output;
        // "frames: N frames ok, N bad, ..." as describeParserStats writes it.
        const std::size_t framesAt = output.find("frames: ");
        std::array<unsigned long long, 8> n{};
        const int read =
            framesAt == std::string::npos
                ? 0
                : std::sscanf(output.c_str() + framesAt,
                              "frames: %llu frames ok, %llu bad, %llu checksum failures, %llu "
                              "overlong lines, %llu bytes skipped, %llu dropped samples, %llu "
                              "counter restarts, %llu board resets",
                              &n[0], &n[1], &n[2], &n[3], &n[4], &n[5], &n[6], &n[7]);
        if (read == 8) {
            outcome.counts = {n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7]};
        } else {
            ADD_FAILURE() << "no frame counts in: " << output;
        }
        std::istringstream text(readBytes(csv()));
        outcome.csvEndsWithLineBreak = text.str().ends_with('\n');
        bool inData = false;
        for (std::string line; std::getline(text, line);) {
            if (inData) {
                outcome.csvLines.push_back(line);
            }
            inData = inData || line.starts_with("time_s,");
        }
        return outcome;
    }

    std::string output;

private:
    // False at the end of the output or the deadline.
    bool readSome() {
        pollfd ready{output_, POLLIN, 0};
        if (Clock::now() >= deadline_ || ::poll(&ready, 1, 100) < 0) {
            return false;
        }
        if ((ready.revents & (POLLIN | POLLHUP)) == 0) {
            return true;
        }
        std::array<char, 4096> chunk{};
        const ssize_t n = ::read(output_, chunk.data(), chunk.size());
        if (n > 0) {
            output.append(chunk.data(), static_cast<std::size_t>(n));
        }
        return n > 0;
    }

    fs::path folder_;
    pid_t pid_ = -1;
    int output_ = -1;
    Clock::time_point deadline_ = Clock::now() + std::chrono::seconds(30);
};

// Runs vgyro-cli record on a pty, feeds it with `write`, waits until the raw capture holds
// `expectedRawBytes`, unplugs, stops it while it waits for the port, and collects what it
// printed and wrote.
template <typename Write>
RecordOutcome recordOverPty(const std::string& spec, std::size_t expectedRawBytes, Write write) {
    test::PtyPair pty;
    RecordRun run({"--port", pty.slavePath(), "--format", spec});
    write(pty);
    run.waitForRawBytes(expectedRawBytes);
    pty.closeMaster();
    run.waitForOutput("to come back");
    run.stop();
    return run.finish();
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

// The unplug: the "device path" is a symlink to a pty's slave, as /dev/serial/by-id/...
// names a USB adapter; the board goes away (its master closes and the link vanishes, as the
// by-id link does, so a pty number another test reuses is never opened in its place) and
// comes back as a new pty that the symlink then names.
class PluggedBoard {
public:
    explicit PluggedBoard(fs::path devicePath)
        : devicePath_(std::move(devicePath)) {
        plugIn();
    }
    const fs::path& devicePath() const { return devicePath_; }
    bool write(std::span<const std::uint8_t> bytes) const { return pty_->write(bytes); }
    void unplug() {
        pty_.reset();
        fs::remove(devicePath_);
    }
    // A new pty, named by the symlink in one step (rename over it).
    void plugIn() {
        pty_ = std::make_unique<test::PtyPair>();
        const fs::path next = devicePath_.string() + ".next";
        fs::create_symlink(pty_->slavePath(), next);
        fs::rename(next, devicePath_);
    }

private:
    fs::path devicePath_;
    std::unique_ptr<test::PtyPair> pty_;
};

// The number after `key` in text; NaN when key is not there.
double numberAfter(const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + key.size()));
}

std::size_t markerCount(const std::vector<std::string>& lines) {
    return static_cast<std::size_t>(std::count_if(
        lines.begin(), lines.end(), [](const std::string& line) { return line.starts_with('#'); }));
}

std::string asText(const Bytes& bytes) {
    return {bytes.begin(), bytes.end()};
}

TEST(RecordUnplug, TheRecordingGoesOnInANewSegmentWhenThePortComesBack) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    const fs::path device =
        fs::temp_directory_path() / ("vgyro_board_" + std::to_string(::getpid()));
    PluggedBoard board(device);
    RecordRun run({"--port", device.string(), "--format", kBinarySpec});
    // Connection 1: frames 0 .. 399, then the cable comes loose in the middle of frame 400.
    Bytes first = framesOf(encoder, 0, 400);
    Bytes cutFrame;
    appendFrame(encoder, 400, cutFrame);
    constexpr std::size_t kHalf = kFrameBytes / 2;
    ASSERT_FALSE(syncIn(cutFrame, 1, kHalf));
    first.insert(first.end(), cutFrame.begin(), cutFrame.begin() + kHalf);
    board.write(first);
    run.waitForRawBytes(first.size());
    const Clock::time_point unplugged = Clock::now();
    board.unplug();
    const Clock::time_point lostSeen =
        run.waitForOutput("; waiting for " + device.string() + " to come back");
    std::this_thread::sleep_for(std::chrono::seconds(1));
    board.plugIn();
    const Clock::time_point pluggedIn = Clock::now();
    const Clock::time_point backSeen = run.waitForOutput("away: new segment 2");
    // Connection 2: the board was power-cycled by the replug and counts from 0 again.
    const Bytes second = framesOf(encoder, 0, 300);
    board.write(second);
    run.waitForRawBytes(second.size(), 2);
    run.stop();
    const RecordOutcome outcome = run.finish();
    fs::remove(device);

    EXPECT_EQ(outcome.exitCode, 0);
    // The half frame is dropped as skipped bytes, not joined to connection 2's first frame
    // (which would fail its CRC); the reopened stream continues nothing, so its counter
    // going back to 0 is neither a board reset nor dropped samples.
    EXPECT_EQ(outcome.counts.ok, 700U);
    EXPECT_EQ(outcome.counts.checksum, 0U);
    EXPECT_EQ(outcome.counts.skipped, kHalf);
    EXPECT_EQ(outcome.counts.dropped, 0U);
    EXPECT_EQ(outcome.counts.resets, 0U);
    // Every frame of both connections in order, one marker between them.
    std::vector<std::uint64_t> counters = range(0, 400);
    const std::vector<std::uint64_t> again = range(0, 300);
    counters.insert(counters.end(), again.begin(), again.end());
    EXPECT_EQ(gyro1Column(outcome.csvLines), gyro1Of(counters));
    EXPECT_EQ(markerCount(outcome.csvLines), 1U);
    ASSERT_GT(outcome.csvLines.size(), 400U);
    const std::string& marker = outcome.csvLines[400];
    EXPECT_TRUE(marker.starts_with("# segment 2: port reopened after a gap of ")) << marker;
    // The gap record measured lies between what the test saw: the port was lost before
    // record said so and found after the new pty was named; lost after the unplug, found
    // before record said so.
    const double gapS = numberAfter(marker, "after a gap of ");
    const double shortestS = std::chrono::duration<double>(pluggedIn - lostSeen).count();
    const double longestS = std::chrono::duration<double>(backSeen - unplugged).count();
    EXPECT_GE(gapS, shortestS - 0.001);
    EXPECT_LE(gapS, longestS + 0.001);
    EXPECT_EQ(numberAfter(outcome.output, "reconnects: "), 1.0) << outcome.output;
    EXPECT_EQ(numberAfter(outcome.output, "time without the port: "), gapS);
    EXPECT_NE(outcome.output.find("segments: 2"), std::string::npos);
    EXPECT_NE(outcome.output.find("port reopened after a gap of "), std::string::npos);
    // The raw capture: one file per connection, each exactly the bytes written.
    EXPECT_EQ(readBytes(run.raw(1)), asText(first));
    EXPECT_EQ(readBytes(run.raw(2)), asText(second));
}

TEST(RecordUnplug, APortThatNeverComesBackEndsAtTheDurationWithTheDataSoFar) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    const fs::path device =
        fs::temp_directory_path() / ("vgyro_gone_board_" + std::to_string(::getpid()));
    PluggedBoard board(device);
    constexpr double kDurationS = 3.0;
    const Clock::time_point started = Clock::now();
    RecordRun run({"--port", device.string(), "--format", kBinarySpec, "--duration", "3"});
    const Clock::time_point csvSeen = Clock::now();
    const Bytes bytes = framesOf(encoder, 0, 200);
    board.write(bytes);
    run.waitForRawBytes(bytes.size());
    const Clock::time_point unplugged = Clock::now();
    board.unplug();
    const Clock::time_point lostSeen = run.waitForOutput("to come back");
    const RecordOutcome outcome = run.finish(); // on its own, at the duration
    const Clock::time_point ended = Clock::now();
    fs::remove(device);

    EXPECT_EQ(outcome.exitCode, 0);
    // --duration is wall time with the wait in it: record started after the spawn and
    // before its CSV was seen, and ends within a wait step (at most 0.25 s, cut to what is
    // left of the duration) after it; 1 s of slack for a loaded machine.
    const double runS = std::chrono::duration<double>(ended - started).count();
    EXPECT_GE(runS, kDurationS);
    EXPECT_LE(runS, kDurationS + std::chrono::duration<double>(csvSeen - started).count() + 1.0);
    EXPECT_NE(outcome.output.find("the port did not come back: recorded 200 samples"),
              std::string::npos)
        << outcome.output;
    EXPECT_EQ(numberAfter(outcome.output, "reconnects: "), 0.0);
    EXPECT_NE(outcome.output.find("(still lost at the end)"), std::string::npos);
    // Without the port from the loss (after the unplug, before record said so) to the end
    // (the duration after a start between the spawn and the CSV).
    const double awayS = numberAfter(outcome.output, "time without the port: ");
    const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
    EXPECT_GE(awayS, kDurationS - seconds(lostSeen - started) - 0.001);
    EXPECT_LE(awayS, kDurationS + seconds(csvSeen - unplugged) + 0.5);
    EXPECT_EQ(outcome.counts.ok, 200U);
    EXPECT_EQ(gyro1Column(outcome.csvLines), gyro1Of(range(0, 200)));
    EXPECT_EQ(markerCount(outcome.csvLines), 0U);
    EXPECT_TRUE(outcome.csvEndsWithLineBreak);
    EXPECT_EQ(readBytes(run.raw()), asText(bytes));
}

TEST(RecordUnplug, SigtermWhileWaitingForThePortEndsWithTheFilesComplete) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    const fs::path device =
        fs::temp_directory_path() / ("vgyro_stopped_board_" + std::to_string(::getpid()));
    PluggedBoard board(device);
    RecordRun run({"--port", device.string(), "--format", kBinarySpec});
    const Bytes bytes = framesOf(encoder, 0, 300);
    board.write(bytes);
    run.waitForRawBytes(bytes.size());
    board.unplug();
    run.waitForOutput("to come back");
    const Clock::time_point stopped = Clock::now();
    run.stop();
    const RecordOutcome outcome = run.finish();
    fs::remove(device);

    EXPECT_EQ(outcome.exitCode, 0);
    // The wait is in steps of 0.25 s that the signal cuts short.
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - stopped).count(), 2.0);
    EXPECT_NE(outcome.output.find("stopped: recorded 300 samples"), std::string::npos)
        << outcome.output;
    EXPECT_EQ(numberAfter(outcome.output, "reconnects: "), 0.0);
    EXPECT_EQ(outcome.counts.ok, 300U);
    EXPECT_EQ(gyro1Column(outcome.csvLines), gyro1Of(range(0, 300)));
    EXPECT_TRUE(outcome.csvEndsWithLineBreak);
    EXPECT_EQ(readBytes(run.raw()), asText(bytes));
}

TEST(RecordUnplug, APortThatFailsRightAfterReopeningLeavesNoEmptySegments) {
    const FrameEncoder encoder(FrameFormat::parse(kBinarySpec));
    const fs::path device =
        fs::temp_directory_path() / ("vgyro_flaky_board_" + std::to_string(::getpid()));
    PluggedBoard board(device);
    RecordRun run({"--port", device.string(), "--format", kBinarySpec});
    const Bytes first = framesOf(encoder, 0, 100);
    board.write(first);
    run.waitForRawBytes(first.size());
    board.unplug();
    run.waitForOutput("to come back");
    // Three times the port opens and is gone again before a byte came.
    constexpr std::size_t kFlaps = 3;
    for (std::size_t k = 1; k <= kFlaps; ++k) {
        board.plugIn();
        run.waitForOutput("s away: new segment 2", k);
        board.unplug();
        run.waitForOutput("to come back", k + 1);
    }
    board.plugIn();
    run.waitForOutput("s away: new segment 2", kFlaps + 1);
    const Bytes second = framesOf(encoder, 100, 100);
    board.write(second);
    run.waitForRawBytes(second.size(), 2);
    run.stop();
    const RecordOutcome outcome = run.finish();
    fs::remove(device);

    EXPECT_EQ(outcome.exitCode, 0);
    EXPECT_EQ(outcome.counts.ok, 200U);
    EXPECT_EQ(gyro1Column(outcome.csvLines), gyro1Of(range(0, 200)));
    // One segment and one more raw file, for the connection that brought bytes; its gap
    // is all the time without a working port.
    EXPECT_EQ(markerCount(outcome.csvLines), 1U);
    EXPECT_EQ(numberAfter(outcome.output, "reconnects: "), static_cast<double>(kFlaps + 1));
    ASSERT_GT(outcome.csvLines.size(), 100U);
    EXPECT_EQ(numberAfter(outcome.csvLines[100], "after a gap of "),
              numberAfter(outcome.output, "time without the port: "));
    EXPECT_EQ(readBytes(run.raw(2)), asText(second));
    EXPECT_FALSE(fs::exists(run.raw(3)));
}

} // namespace
} // namespace vgyro
