// vgyro-cli record: a live stream (a serial device or pseudo-terminal, or a replayed
// capture) recorded without the GUI: the raw bytes and the decoded samples, through the same
// frame parser as the live mode, with its frame counts at the end.
#include "app/cli/arguments.hpp"
#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/serial_device.hpp"
#include "core/io/text_format.hpp"
#include "core/stream/capture_reader.hpp"
#include "core/stream/frame_parser.hpp"
#include "core/stream/stream_recorder.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <optional>
#include <ostream>
#include <poll.h>
#include <stdexcept>
#include <unistd.h>

namespace vgyro::cli {
namespace {

constexpr auto kFlushInterval = std::chrono::seconds(1); // what a crash may lose at most
constexpr int kPollTimeoutMs = 100;
constexpr int kReopenIntervalMs = 250; // how often a lost port is looked for

std::vector<OptionSpec> recordOptions() {
    return {{"port", "DEV", "serial device or pseudo-terminal to read (set to raw mode)"},
            {"replay", "FILE", "a raw capture to read instead, as fast as possible"},
            {"baud", "RATE", "serial device: line speed in baud (default: leave as it is)"},
            {"format", "SPEC", "frame format (required), e.g. ascii:gyros=6,counter,time"},
            {"fs", "HZ",
             "nominal sample rate: time = sample index / fs when the frames carry "
             "no time (default: arrival time)"},
            {"duration", "S", "stop after S seconds (default: until Ctrl-C or the end)"},
            {"output", "DIR", "folder for <stem>.bin and <stem>.csv (required)"},
            {"help", "", "show this help"}};
}

// The open source of bytes: a device (polled) or a capture file. A terminal device that
// goes away (unplugged) can be opened again by its path with the same settings.
class ByteSource {
public:
    ByteSource(const Arguments& args) {
        const auto port = args.value("port");
        const auto replay = args.value("replay");
        if (port.has_value() == replay.has_value()) {
            throw std::invalid_argument("record: give either --port DEV or --replay FILE");
        }
        path_ = port ? *port : *replay;
        description_ = (port ? "serial " : "replay ") + path_;
        fd_ = ::open(path_.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
        if (fd_ < 0) {
            throw systemError(path_ + ": cannot open");
        }
        if (const auto text = args.value("baud")) {
            baud_ = parseInteger(*text, "--baud");
            description_ += " at " + *text + " Bd";
        }
        if (port && ::isatty(fd_) == 1) {
            makeRawTerminal(fd_, path_, baud_);
            reopenable_ = true;
        } else if (baud_) {
            ::close(fd_);
            throw std::invalid_argument("--baud: " + path_ + " is not a serial device");
        }
    }
    ~ByteSource() { close(); }
    ByteSource(const ByteSource&) = delete;
    ByteSource& operator=(const ByteSource&) = delete;

    // Bytes read into buffer: 0 when nothing came within the poll timeout; nullopt at the
    // end (end of the file, the device gone).
    std::optional<std::size_t> read(std::span<std::uint8_t> buffer) {
        pollfd ready{fd_, POLLIN, 0};
        const int polled = ::poll(&ready, 1, kPollTimeoutMs);
        if (polled <= 0) {
            return polled == 0 || errno == EINTR ? std::optional<std::size_t>(0) : std::nullopt;
        }
        const ssize_t count = ::read(fd_, buffer.data(), buffer.size());
        if (count > 0) {
            return static_cast<std::size_t>(count);
        }
        if (count < 0 && (errno == EINTR || errno == EAGAIN)) {
            return 0;
        }
        return std::nullopt; // 0: end of file or a hung-up tty; EIO/ENXIO: the device is gone
    }

    // A terminal device (a serial port or pseudo-terminal): when it ends it was lost, and
    // may come back. A FIFO or a file that ends has ended.
    bool reopenable() const { return reopenable_; }
    void close() {
        if (fd_ >= 0) {
            ::close(fd_);
            fd_ = -1;
        }
    }
    // After close(): whether the path is a terminal device again, opened in raw mode at the
    // same speed. Never blocks (O_NONBLOCK while opening: a serial line without carrier).
    bool reopen() {
        const int fd = ::open(path_.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
        if (fd < 0) {
            return false;
        }
        try {
            if (::isatty(fd) != 1 || ::fcntl(fd, F_SETFL, 0) != 0) {
                ::close(fd);
                return false;
            }
            makeRawTerminal(fd, path_, baud_);
        } catch (const std::system_error&) { // not ready yet (still being set up)
            ::close(fd);
            return false;
        }
        fd_ = fd;
        return true;
    }

    const std::string& path() const { return path_; }
    const std::string& description() const { return description_; }

private:
    std::string path_;
    std::string description_;
    std::optional<long long> baud_;
    bool reopenable_ = false;
    int fd_ = -1;
};

// Seconds rounded to the millisecond: what the messages and markers print.
double roundedS(std::chrono::duration<double> seconds) {
    return std::round(seconds.count() * 1000.0) / 1000.0;
}

std::string secondsText(std::chrono::duration<double> seconds) {
    return shortestNumberText(roundedS(seconds));
}

// time_s of each sample: the device time, else sample index / fs, else arrival time.
class TimeBase {
public:
    TimeBase(const FrameFormat& format, std::optional<double> fsHz)
        : hasTime_(format.hasTime)
        , fsHz_(fsHz) {}

    std::string description() const {
        return hasTime_ ? "the frames' device time [s]"
               : fsHz_  ? "sample index / fs (dropped samples leave gaps)"
                        : "arrival time since the start [s]";
    }

    void stamp(const SampleBlock& block, std::chrono::steady_clock::time_point start,
               std::vector<double>& timeS) const {
        timeS.clear();
        const double arrivalS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (std::size_t k = 0; k < block.sampleIndex.size(); ++k) {
            timeS.push_back(hasTime_ ? block.deviceTimeS[k]
                            : fsHz_  ? static_cast<double>(block.sampleIndex[k]) / *fsHz_
                                     : arrivalS);
        }
    }

private:
    bool hasTime_;
    std::optional<double> fsHz_;
};

// The time a lost port has been away: the reconnects and the total time without it.
class PortOutages {
public:
    using Clock = std::chrono::steady_clock;

    bool waiting() const { return waiting_; }
    void lost(Clock::time_point now) {
        waiting_ = true;
        lostAt_ = now;
    }
    // The port is back: the gap it was away.
    std::chrono::duration<double> back(Clock::time_point now) {
        const std::chrono::duration<double> gap = now - lostAt_;
        waiting_ = false;
        ++reconnects_;
        awayS_ += gap;
        return gap;
    }
    int reconnects() const { return reconnects_; }
    // Including a wait still going on at now.
    std::chrono::duration<double> away(Clock::time_point now) const {
        return waiting_ ? awayS_ + std::chrono::duration<double>(now - lostAt_) : awayS_;
    }

private:
    bool waiting_ = false;
    Clock::time_point lostAt_{};
    int reconnects_ = 0;
    std::chrono::duration<double> awayS_{0.0};
};

} // namespace

int recordCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = recordOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp("vgyro-cli record --port DEV|--replay FILE --format SPEC -o DIR "
                          "[options]",
                          "Records a live stream without the GUI: the raw bytes (<stem>.bin, "
                          "replayable with the same format) and the decoded samples (<stem>.csv, "
                          "read by every command), appended in whole lines every second, so a "
                          "crash loses at most that second. Prints the frame counts (bad frames, "
                          "checksum failures, bytes skipped, dropped samples, board resets) at "
                          "the end; a board reset starts a new segment, marked '# segment N' in "
                          "the CSV. A port that goes away (unplugged) is waited for and opened "
                          "again every 0.25 s with the same settings; the recording goes on in "
                          "a new segment and a new raw file (<stem>-reopened-N.bin), and the "
                          "reconnects and the time without the port are printed at the end. "
                          "--duration counts the wall time, the gaps included.",
                          specs);
        return 0;
    }
    const auto spec = args.value("format");
    const auto folder = args.value("output");
    if (!spec || !folder) {
        throw std::invalid_argument("record: give --format SPEC and -o DIR (see --help)");
    }
    if (!std::filesystem::is_directory(*folder)) {
        throw std::invalid_argument("-o " + *folder + ": not a folder");
    }
    std::optional<double> fsHz;
    if (const auto text = args.value("fs")) {
        fsHz = parseNumber(*text, "--fs");
        if (!(*fsHz > 0.0) || !std::isfinite(*fsHz)) {
            throw std::invalid_argument("--fs: must be > 0 Hz");
        }
    }
    std::optional<std::chrono::duration<double>> duration;
    if (const auto text = args.value("duration")) {
        const double seconds = parseNumber(*text, "--duration");
        if (!(seconds > 0.0) || !std::isfinite(seconds)) {
            throw std::invalid_argument("--duration: must be > 0 s");
        }
        duration = std::chrono::duration<double>(seconds);
    }
    FrameParser parser(FrameFormat::parse(*spec));
    const FrameFormat& format = parser.format();
    const TimeBase timeBase(format, fsHz);
    const StopSignals signals;
    ByteSource source(args);
    StreamRecorder recorder(*folder, {source.description(), format.spec(), timeBase.description(),
                                      fsHz.value_or(0.0), format.gyroCount, format.hasReference});

    const auto start = std::chrono::steady_clock::now();
    auto lastFlush = start;
    std::array<std::uint8_t, 1 << 16> buffer{};
    SampleBlock block;
    std::vector<double> timeS;
    const auto record = [&](std::span<const std::uint8_t> bytes) {
        recorder.appendRaw(bytes);
        parser.feed(bytes, block);
        timeBase.stamp(block, start, timeS);
        recorder.appendSamples(block, timeS);
        block.clear();
    };
    const auto elapsed = [&start] { return std::chrono::steady_clock::now() - start; };
    PortOutages outages;
    std::chrono::duration<double> gapBeforeNextBytes{0.0}; // since the last bytes read
    bool ended = false;
    while (!stopRequested.load() && !(duration && elapsed() >= *duration)) {
        if (outages.waiting()) {
            if (!source.reopen()) {
                double waitMs = kReopenIntervalMs; // or until --duration ends
                if (duration) {
                    const std::chrono::duration<double, std::milli> left = *duration - elapsed();
                    waitMs = std::clamp(left.count(), 1.0, waitMs);
                }
                ::poll(nullptr, 0, static_cast<int>(waitMs)); // a signal ends it early
                continue;
            }
            const auto gap = outages.back(std::chrono::steady_clock::now());
            gapBeforeNextBytes += gap;
            std::cerr << "port back at " << secondsText(elapsed()) << " s after "
                      << secondsText(gap) << " s away: new segment " << recorder.segmentCount() + 1
                      << "\n";
            continue;
        }
        const std::optional<std::size_t> count = source.read(buffer);
        if (!count && source.reopenable()) {
            // Unplugged: what came before is kept, a frame cut short is dropped.
            parser.breakOff();
            recorder.flush();
            lastFlush = std::chrono::steady_clock::now();
            source.close();
            outages.lost(std::chrono::steady_clock::now());
            std::cerr << "port lost at " << secondsText(elapsed()) << " s; waiting for "
                      << source.path() << " to come back\n";
            continue;
        }
        if (!count) {
            ended = true;
            break;
        }
        if (*count > 0 && gapBeforeNextBytes.count() > 0.0) {
            // Only now: a port that opens and fails again at once (a half-dead adapter)
            // leaves no empty segments and raw files behind, its gaps add up instead.
            recorder.startSegmentAfterGap(roundedS(gapBeforeNextBytes));
            gapBeforeNextBytes = {};
        }
        record(std::span(buffer.data(), *count));
        if (std::chrono::steady_clock::now() - lastFlush >= kFlushInterval) {
            recorder.flush();
            lastFlush = std::chrono::steady_clock::now();
        }
    }
    parser.finish(block);
    timeBase.stamp(block, start, timeS);
    recorder.appendSamples(block, timeS);
    recorder.flush();
    out << (ended                  ? "the source ended: "
            : stopRequested.load() ? "stopped: "
            : outages.waiting()    ? "the port did not come back: "
                                   : "")
        << "recorded " << recorder.samplesWritten() << " samples to " << recorder.csvPath()
        << " and the raw bytes to " << recorder.rawPaths().front();
    for (std::size_t i = 1; i < recorder.rawPaths().size(); ++i) {
        out << (i == 1 ? " (one file per connection), " : ", ") << recorder.rawPaths()[i];
    }
    out << "\n"
        << "frames: " << describeParserStats(parser.stats()) << "\n";
    if (source.reopenable()) {
        out << "reconnects: " << outages.reconnects() << ", time without the port: "
            << secondsText(outages.away(std::chrono::steady_clock::now())) << " s"
            << (outages.waiting() ? " (still lost at the end)\n" : "\n");
    }
    if (recorder.segmentCount() > 1) {
        out << "segments: " << recorder.segmentCount()
            << " (marked '# segment N' in the CSV; each may start its time again)\n";
        for (std::size_t i = 0; i < recorder.segmentCauses().size(); ++i) {
            out << recorder.segmentCauses()[i] << ": new segment " << i + 2 << "\n";
        }
    }
    if (!parser.lastProblem().empty()) {
        out << "last problem at " << parser.lastProblem() << "\n";
    }
    return 0;
}

} // namespace vgyro::cli
