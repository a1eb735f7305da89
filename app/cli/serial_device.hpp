#pragma once
// What the commands that talk to a live device share: a clean stop on Ctrl-C, standard
// baud rates and raw mode for serial devices and pseudo-terminals.

#include <atomic>
#include <csignal>
#include <optional>
#include <string>
#include <system_error>
#include <termios.h>

namespace vgyro::cli {

// Set by SIGINT/SIGTERM while a StopSignals lives: the command stops after the current
// block and ends cleanly.
extern std::atomic<bool> stopRequested;

// Routes SIGINT and SIGTERM to stopRequested (without SA_RESTART, so a blocked read or
// write returns to check it) and ignores SIGPIPE (a closed reader shows up as EPIPE);
// restores the previous dispositions when the command ends.
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
    struct sigaction previousPipe_ {};
};

// The termios constant of a standard rate; std::invalid_argument naming --baud otherwise.
speed_t baudConstant(long long baud);

// errno with what failed.
std::system_error systemError(const std::string& what);

// Raw mode (no echo, no line discipline) and, when given, the line speed of the terminal fd.
void makeRawTerminal(int fd, const std::string& path, std::optional<long long> baud);

} // namespace vgyro::cli
