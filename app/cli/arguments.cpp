#include "app/cli/arguments.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vgyro::cli {

namespace {
constexpr std::size_t kHelpColumn = 30; // where option help texts start
} // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.size() < 3 || arg.rfind("--", 0) != 0) {
            if (arg == "-o" && i + 1 < args.size()) {
                values_["output"] = args[++i];
                continue;
            }
            positional_.push_back(arg);
            continue;
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& s : specs) {
            if (s.name == name) {
                spec = &s;
            }
        }
        if (spec == nullptr) {
            throw std::invalid_argument("unknown option --" + name + " (see --help)");
        }
        if (spec->valueName.empty()) {
            values_[name] = "";
        } else if (inlineValue) {
            values_[name] = *inlineValue;
        } else if (i + 1 < args.size()) {
            values_[name] = args[++i];
        } else {
            throw std::invalid_argument("option --" + name + " needs a value (" + spec->valueName +
                                        ")");
        }
    }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::nullopt : std::optional<std::string>(it->second);
}

std::string formatHelp(const std::string& usage, const std::string& description,
                       const std::vector<OptionSpec>& specs) {
    std::ostringstream out;
    out << "usage: " << usage << "\n\n" << description << "\n\noptions:\n";
    for (const OptionSpec& s : specs) {
        std::string left = "  --" + s.name + (s.valueName.empty() ? "" : " " + s.valueName);
        if (s.name == "output") {
            left = "  -o, --output " + s.valueName;
        }
        // A long option name puts its help on the next line, keeping the help column.
        out << left
            << (left.size() < kHelpColumn ? std::string(kHelpColumn - left.size(), ' ')
                                          : "\n" + std::string(kHelpColumn, ' '))
            << s.help << '\n';
    }
    return out.str();
}

double parseNumber(const std::string& text, const std::string& what) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        throw std::invalid_argument(what + ": expected a number, got '" + text + "'");
    }
    return value;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::size_t stop = comma == std::string::npos ? text.size() : comma;
        values.push_back(parseNumber(text.substr(start, stop - start), what));
        if (comma == std::string::npos) {
            break;
        }
        start = comma + 1;
    }
    return values;
}

long long parseInteger(const std::string& text, const std::string& what) {
    long long value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) {
        throw std::invalid_argument(what + ": expected a whole number, got '" + text + "'");
    }
    return value;
}

} // namespace vgyro::cli
