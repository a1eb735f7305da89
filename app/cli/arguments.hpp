#pragma once
// Command-line arguments of one vgyro-cli subcommand: --name value options, --flag
// switches and positional arguments, checked against the subcommand's declared options.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vgyro::cli {

struct OptionSpec {
    std::string name;      // without the leading "--"
    std::string valueName; // empty: a flag without value
    std::string help;
};

class Arguments {
public:
    // Throws std::invalid_argument for an unknown option or a missing value.
    Arguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs);

    bool has(const std::string& name) const { return values_.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

private:
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

std::string formatHelp(const std::string& usage, const std::string& description,
                       const std::vector<OptionSpec>& specs);

// Parsing of option values; errors name the option and what was expected.
double parseNumber(const std::string& text, const std::string& what);
std::vector<double> parseNumberList(const std::string& text, const std::string& what);
long long parseInteger(const std::string& text, const std::string& what);

} // namespace vgyro::cli
