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

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <optional>
#include <ostream>
#include <poll.h>
#include <stdexcept>
#include <unistd.h>

namespace vgyro::cli {
namespace {

constexpr auto kFlushInterval = std::chrono::seconds(1); // what a crash may lose at most
constexpr int kPollTimeoutMs = 100;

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

// The open source of bytes: a device (polled) or a capture file.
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
        std::optional<long long> baud;
        if (const auto text = args.value("baud")) {
            baud = parseInteger(*text, "--baud");
            description_ += " at " + *text + " Bd";
        }
        if (port && ::isatty(fd_) == 1) {
            makeRawTerminal(fd_, path_, baud);
        } else if (baud) {
            ::close(fd_);
            throw std::invalid_argument("--baud: " + path_ + " is not a serial device");
        }
    }
    ~ByteSource() { ::close(fd_); }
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
        return std::nullopt; // 0: end of file; EIO/ENXIO: the device is gone
    }

    const std::string& description() const { return description_; }

private:
    std::string path_;
    std::string description_;
    int fd_ = -1;
};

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
                          "the CSV.",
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
    bool ended = false;
    while (!stopRequested.load() &&
           !(duration && std::chrono::steady_clock::now() - start >= *duration)) {
        const std::optional<std::size_t> count = source.read(buffer);
        if (!count) {
            ended = true;
            break;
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
                                   : "")
        << "recorded " << recorder.samplesWritten() << " samples to " << recorder.csvPath()
        << " and the raw bytes to " << recorder.rawPath() << "\n"
        << "frames: " << describeParserStats(parser.stats()) << "\n";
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
