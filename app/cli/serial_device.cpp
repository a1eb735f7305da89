#include "app/cli/serial_device.hpp"

#include <cerrno>
#include <stdexcept>
#include <utility>

namespace vgyro::cli {

std::atomic<bool> stopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

namespace {
extern "C" void requestStop(int /*signal*/) {
    stopRequested.store(true);
}
} // namespace

StopSignals::StopSignals() {
    struct sigaction stop {};
    stop.sa_handler = requestStop; // no SA_RESTART: a blocked call returns to check
    ::sigemptyset(&stop.sa_mask);
    ::sigaction(SIGINT, &stop, &previousInt_);
    ::sigaction(SIGTERM, &stop, &previousTerm_);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN; // a closed reader shows up as EPIPE from write()
    ::sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, &previousPipe_);
    stopRequested.store(false);
}

StopSignals::~StopSignals() {
    ::sigaction(SIGINT, &previousInt_, nullptr);
    ::sigaction(SIGTERM, &previousTerm_, nullptr);
    ::sigaction(SIGPIPE, &previousPipe_, nullptr);
}

speed_t baudConstant(long long baud) {
    static const std::pair<long long, speed_t> kRates[] = {
        {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
        {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
        {921600, B921600},   {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
        {3000000, B3000000}, {4000000, B4000000}};
    for (const auto& [rate, constant] : kRates) {
        if (rate == baud) {
            return constant;
        }
    }
    throw std::invalid_argument(
        "--baud: " + std::to_string(baud) +
        " is not a standard rate; expected 9600, 19200, 38400, 57600, 115200, 230400, 460800, "
        "500000, 921600, 1000000, 1500000, 2000000, 3000000 or 4000000");
}

std::system_error systemError(const std::string& what) {
    return {errno, std::generic_category(), what};
}

void makeRawTerminal(int fd, const std::string& path, std::optional<long long> baud) {
    termios settings{};
    if (::tcgetattr(fd, &settings) != 0) {
        throw systemError(path + ": cannot read the terminal settings");
    }
    ::cfmakeraw(&settings);
    settings.c_cflag |= CLOCAL | CREAD;
    if (baud && ::cfsetspeed(&settings, baudConstant(*baud)) != 0) {
        throw systemError(path + ": cannot set " + std::to_string(*baud) + " baud");
    }
    if (::tcsetattr(fd, TCSANOW, &settings) != 0) {
        throw systemError(path + ": cannot set raw mode");
    }
}

} // namespace vgyro::cli
