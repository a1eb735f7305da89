#pragma once
// The vgyro-cli subcommands. Each takes its arguments (after the subcommand name), writes
// its results to out and returns the process exit code; errors are thrown.

#include <iosfwd>
#include <string>
#include <vector>

namespace vgyro::cli {

int simulateCommand(const std::vector<std::string>& args, std::ostream& out);
int fuseCommand(const std::vector<std::string>& args, std::ostream& out);
int sweepCommand(const std::vector<std::string>& args, std::ostream& out);
int bodeCommand(const std::vector<std::string>& args, std::ostream& out);
int allanCommand(const std::vector<std::string>& args, std::ostream& out);
int convertCommand(const std::vector<std::string>& args, std::ostream& out);
int tuneCommand(const std::vector<std::string>& args, std::ostream& out);
int streamCommand(const std::vector<std::string>& args, std::ostream& out);

} // namespace vgyro::cli
