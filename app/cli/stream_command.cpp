// vgyro-cli stream: a simulated array board. The simulated array goes out as live frames,
// paced to real time (or faster), to standard output, a serial device, a pseudo-terminal,
// a FIFO or a file.

#include "app/cli/cli_inputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/serial_device.hpp"
#include "app/cli/simulation_inputs.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/text_format.hpp"
#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_format.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <stdexcept>
#include <sys/stat.h>
#include <system_error>
#include <termios.h>
#include <thread>
#include <unistd.h>

namespace vgyro::cli {

namespace {

std::vector<OptionSpec> streamOptions() {
    return join(
        {{{"output", "PATH",
           "where the frames go: a serial device or pseudo-terminal (set to raw mode), a FIFO "
           "or a file (default: standard output)"},
          {"format", "SPEC",
           "frame format, e.g. binary:gyros=6,type=int16,order=le,sync=AA55,counter=16,"
           "checksum=crc16,scale=0.01 (default: ascii:gyros=N,sep=comma,counter,time,"
           "reference,scale=1)"},
          {"speed", "X|max", "pace: X times real time (default 1), max = as fast as possible"},
          {"digits", "D", "ASCII: significant digits (default: shortest exact text)"},
          {"baud", "RATE", "serial device: line speed in baud (default: leave as it is)"}},
         simulationOptionSpecs("duration [s] (default: until Ctrl-C or the reader closes)"),
         {{"help", "", "show this help"}}});
}

// Sample rate multiplier; nullopt = unpaced.
std::optional<double> parseSpeed(const std::string& text) {
    if (text == "max") {
        return std::nullopt;
    }
    const double speed = parseNumber(text, "--speed");
    if (speed <= 0.0) {
        throw std::invalid_argument("--speed: expected a positive number or max, got '" + text +
                                    "'");
    }
    return speed;
}

// Where the bytes go. A regular file is written through a temporary file and renamed when
// the stream ends (readers never see a half-written capture); devices, FIFOs and standard
// output get the bytes as they come.
class FrameSink {
public:
    // path empty: standard output.
    FrameSink(const std::string& path, std::optional<long long> baud)
        : path_(path.empty() ? "standard output" : path) {
        if (path.empty()) {
            fd_ = STDOUT_FILENO;
            return;
        }
        struct stat status {};
        const bool exists = ::stat(path.c_str(), &status) == 0;
        if (!exists && isUnderDev(path)) { // a capture file under /dev is a missing device
            throw std::invalid_argument(path + ": no such device (is the board plugged in?)");
        }
        if (!exists || S_ISREG(status.st_mode)) {
            file_ = std::make_unique<AtomicFileWriter>(path);
            return;
        }
        fd_ = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd_ < 0) {
            throw systemError(path + ": cannot open for writing");
        }
        ownsFd_ = true;
        if (::isatty(fd_) == 1) {
            makeRawTerminal(fd_, path_, baud);
        } else if (baud) {
            throw std::invalid_argument("--baud: " + path + " is not a serial device");
        }
    }
    ~FrameSink() {
        if (ownsFd_) {
            ::close(fd_);
        }
    }
    FrameSink(const FrameSink&) = delete;
    FrameSink& operator=(const FrameSink&) = delete;

    // The number of bytes written: fewer than given when the reader has gone (pipe closed,
    // pseudo-terminal or device gone) or a stop was requested while the write was blocked.
    std::size_t write(std::span<const std::uint8_t> bytes) {
        if (file_) {
            file_->stream().write(reinterpret_cast<const char*>(bytes.data()),
                                  static_cast<std::streamsize>(bytes.size()));
            return bytes.size();
        }
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t written = ::write(fd_, bytes.data() + done, bytes.size() - done);
            if (written >= 0) {
                done += static_cast<std::size_t>(written);
            } else if (errno == EPIPE || errno == EIO || errno == ENXIO) {
                readerGone_ = true;
                break;
            } else if (errno != EINTR) {
                throw systemError(path_ + ": write failed");
            } else if (stopRequested.load()) {
                break;
            }
        }
        return done;
    }

    // Renames a file capture into place; drains a device's output queue.
    void finish() {
        if (file_) {
            file_->commit();
        } else if (!readerGone_ && ::isatty(fd_) == 1) {
            ::tcdrain(fd_);
        }
    }

    bool readerGone() const { return readerGone_; }
    const std::string& path() const { return path_; }

private:
    static bool isUnderDev(const std::string& path) {
        std::error_code error;
        const std::filesystem::path parent =
            std::filesystem::weakly_canonical(std::filesystem::absolute(path), error).parent_path();
        const std::string text = parent.string();
        return text == "/dev" || text.starts_with("/dev/");
    }

    std::string path_;
    int fd_ = -1;
    bool ownsFd_ = false;
    bool readerGone_ = false;
    std::unique_ptr<AtomicFileWriter> file_;
};

FrameFormat frameFormat(const Arguments& args, int gyroCount) {
    if (const auto spec = args.value("format")) {
        FrameFormat format = FrameFormat::parse(*spec);
        if (format.gyroCount != gyroCount) {
            throw std::invalid_argument(
                "stream: --format has gyros=" + std::to_string(format.gyroCount) +
                " but the simulated array has " + std::to_string(gyroCount) +
                " gyros (see --gyros)");
        }
        return format;
    }
    FrameFormat format;
    format.encoding = FrameEncoding::Ascii;
    format.gyroCount = gyroCount;
    format.hasCounter = true;
    format.hasTime = true;
    format.hasReference = true;
    return format;
}

} // namespace

int streamCommand(const std::vector<std::string>& argv, std::ostream& out) {
    const auto specs = streamOptions();
    const Arguments args(argv, specs);
    if (args.has("help")) {
        out << formatHelp(
            "vgyro-cli stream [PRESET] [-o PATH] [options]",
            "A simulated array board: streams a simulated gyro array as live ASCII or binary\n"
            "frames, paced to real time, for the live mode without hardware, e.g. with\n"
            "  socat pty,raw,echo=0,link=/tmp/board pty,raw,echo=0,link=/tmp/app\n"
            "and -o /tmp/board, the application reading /tmp/app. In the frames the sample\n"
            "counter is the sample number, the time is sample number / fs [s] and the reference\n"
            "is the true rate [deg/s]. Progress and the summary go to stderr when the frames go\n"
            "to standard output.\n" +
                presetHelp() + "Without a preset, --input, --arw and --rrw describe the array.",
            specs);
        return 0;
    }
    const SimulationSpec spec = simulationSpec(args, "stream");
    const double fsHz = spec.array.fsHz();
    std::optional<std::int64_t> totalSamples;
    if (args.has("duration")) {
        if (!(spec.durationS > 0.0)) {
            throw std::invalid_argument("stream: --duration must be > 0 s");
        }
        // Beyond 2^62 samples (at 1 kHz, 1.5e8 years) llround would overflow.
        const double samples = spec.durationS * fsHz;
        if (!(samples < 0x1p62)) {
            throw std::invalid_argument("stream: --duration " + shortestNumberText(spec.durationS) +
                                        " s at " + shortestNumberText(fsHz) +
                                        " Hz is more than 2^62 samples");
        }
        totalSamples = std::max<std::int64_t>(1, std::llround(samples));
    }
    const std::optional<double> speed = parseSpeed(args.value("speed").value_or("1"));
    FrameEncoderOptions encoderOptions;
    if (const auto digits = args.value("digits")) {
        encoderOptions.significantDigits = static_cast<int>(parseInteger(*digits, "--digits"));
        if (encoderOptions.significantDigits < 1) {
            throw std::invalid_argument("--digits: expected 1 to 17, got '" + *digits + "'");
        }
    }
    const FrameEncoder encoder(frameFormat(args, spec.array.gyroCount()), encoderOptions);
    std::optional<long long> baud;
    if (const auto text = args.value("baud")) {
        baud = parseInteger(*text, "--baud");
        baudConstant(*baud); // reject a non-standard rate before opening anything
    }

    const StopSignals signals;
    FrameSink sink(outputPath(args, "output", simulationInputFiles(args)).value_or(""), baud);
    // The data may be on standard output: the summary goes to stderr then.
    std::ostream& report = args.has("output") ? out : std::cerr;

    ArraySimulator simulator(spec.array, spec.input, spec.seed, spec.initialBiasDps);
    // Paced: wake every ~5 ms of stream time at most; unpaced: large blocks.
    const std::int64_t batch =
        speed ? std::max<std::int64_t>(1, std::llround(fsHz * *speed * 0.005)) : 4096;
    const auto start = std::chrono::steady_clock::now();
    const auto sendTime = [&](std::int64_t sample) {
        const double seconds = static_cast<double>(sample) / (fsHz * speed.value_or(1.0));
        return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(seconds));
    };
    std::vector<std::uint8_t> bytes;
    std::vector<std::size_t> frameEnds; // byte offset after each frame of the block
    std::int64_t sent = 0;              // samples whose whole frame was written
    std::uint64_t bytesSent = 0;
    const std::int64_t limit = totalSamples.value_or(std::numeric_limits<std::int64_t>::max());
    while (sent < limit && !stopRequested.load()) {
        std::int64_t count = std::min(batch, limit - sent);
        if (speed) {
            // Everything due now, then sleep until the next batch is due.
            const auto now = std::chrono::steady_clock::now();
            const double dueS = std::chrono::duration<double>(now - start).count() * *speed;
            const auto due = static_cast<std::int64_t>(std::floor(dueS * fsHz)) + 1;
            count = std::clamp<std::int64_t>(due - sent, 0,
                                             std::min<std::int64_t>(limit - sent, 65536));
            if (count == 0) {
                std::this_thread::sleep_until(sendTime(std::min(sent + batch - 1, limit - 1)));
                continue;
            }
        }
        const Recording block = simulator.nextBlock(count);
        bytes.clear();
        frameEnds.clear();
        for (Eigen::Index k = 0; k < block.sampleCount(); ++k) {
            const double* rates = block.ratesDps.col(k).data();
            encoder.append({std::span(rates, static_cast<std::size_t>(block.gyroCount())),
                            static_cast<std::uint64_t>(sent + k), block.timeS(k),
                            (*block.referenceDps)(k)},
                           bytes);
            frameEnds.push_back(bytes.size());
        }
        const std::size_t written = sink.write(bytes);
        bytesSent += written;
        sent += std::upper_bound(frameEnds.begin(), frameEnds.end(), written) - frameEnds.begin();
        if (written < bytes.size()) {
            break;
        }
    }
    sink.finish();
    const std::string what =
        std::to_string(sent) + " samples (" + shortestNumberText(static_cast<double>(sent) / fsHz) +
        " s at " + shortestNumberText(fsHz) + " Hz), " + std::to_string(bytesSent) + " bytes";
    if (sink.readerGone()) {
        report << "vgyro-cli stream: the reader closed " << sink.path() << " after " << what
               << "\n";
    } else {
        report << (stopRequested.load() ? "stopped: streamed " : "streamed ") << what << " as "
               << encoder.format().spec() << " to " << sink.path() << "\n";
    }
    return 0;
}

} // namespace vgyro::cli
