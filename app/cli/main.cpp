// vgyro-cli: the command-line twin of the virtual gyroscope application.
#include "app/cli/commands.hpp"

#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

const char* const kUsage =
    "usage: vgyro-cli COMMAND [options]\n"
    "\n"
    "Fuses the rates of a MEMS gyro array with the paper's two Kalman models.\n"
    "\n"
    "commands:\n"
    "  simulate   simulate an array (paper presets or custom) -> CSV\n"
    "  fuse       both models over a recording -> statistics table, fused CSV\n"
    "  sweep      the direct model over a list of q_omega -> table like the paper's\n"
    "  bode       frequency response, DC gain and -3 dB bandwidth per q_omega\n"
    "  tune       the best q_omega: against the reference, or by maximum likelihood\n"
    "  allan      Allan deviation of a static recording -> ARW, RRW, bias instability\n"
    "  convert    a recording from CSV to .mat or back (by the file extensions)\n"
    "  stream     a simulated array board: live ASCII or binary frames, real-time paced\n"
    "  record     a live stream (serial device or replayed capture) -> raw bytes + CSV\n"
    "\n"
    "'vgyro-cli COMMAND --help' describes each command; 'vgyro-cli --version' prints the\n"
    "version.\n";

} // namespace

int main(int argc, char** argv) {
    using Command = std::function<int(const std::vector<std::string>&, std::ostream&)>;
    const std::map<std::string, Command> commands = {
        {"simulate", vgyro::cli::simulateCommand}, {"fuse", vgyro::cli::fuseCommand},
        {"sweep", vgyro::cli::sweepCommand},       {"bode", vgyro::cli::bodeCommand},
        {"allan", vgyro::cli::allanCommand},       {"convert", vgyro::cli::convertCommand},
        {"stream", vgyro::cli::streamCommand},     {"tune", vgyro::cli::tuneCommand},
        {"record", vgyro::cli::recordCommand}};
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args.front() == "--help" || args.front() == "-h") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    if (args.front() == "--version") {
        std::cout << "vgyro-cli " VGYRO_VERSION "\n";
        return 0;
    }
    const auto command = commands.find(args.front());
    if (command == commands.end()) {
        std::cerr << "vgyro-cli: unknown command '" << args.front() << "'\n" << kUsage;
        return 2;
    }
    try {
        return command->second({args.begin() + 1, args.end()}, std::cout);
    } catch (const std::exception& error) {
        std::cerr << "vgyro-cli " << args.front() << ": error: " << error.what() << '\n';
        return 1;
    }
}
