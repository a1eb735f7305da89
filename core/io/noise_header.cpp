#include "core/io/noise_header.hpp"

#include "core/io/text_file.hpp"
#include "core/model/units.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vgyro {

namespace {

// Shortest text that reads back to the same double.
std::string joinNumbers(const std::vector<double>& values) {
    std::string text;
    for (std::size_t i = 0; i < values.size(); ++i) {
        char buffer[32];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
        text += (i ? "," : "") + std::string(buffer, result.ptr);
    }
    return text;
}

std::vector<double> numberList(const std::string& text, const std::string& line) {
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        std::string item = text.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(" \t\r"));
        item.erase(item.find_last_not_of(" \t\r") + 1);
        double value = 0.0;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (item.empty() || error != std::errc() || end != item.data() + item.size()) {
            throw std::invalid_argument(line + ": '" + item + "' is not a number");
        }
        values.push_back(value);
        start = comma + 1;
    }
    return values;
}

std::vector<double> perGyro(std::vector<double> values, int gyroCount, const std::string& line) {
    if (values.size() == 1) {
        return std::vector<double>(static_cast<std::size_t>(gyroCount), values.front());
    }
    if (values.size() != static_cast<std::size_t>(gyroCount)) {
        throw std::invalid_argument(line + " has " + std::to_string(values.size()) +
                                    " values, expected 1 or " + std::to_string(gyroCount));
    }
    return values;
}

} // namespace

std::string headerLineText(const HeaderParameters& header, const std::string& key) {
    const auto entry = header.find(key);
    return "header line '# " + key + "=" + (entry == header.end() ? "" : entry->second) + "'";
}

std::vector<double> headerNumberList(const HeaderParameters& header, const std::string& key) {
    const auto entry = header.find(key);
    return numberList(entry == header.end() ? "" : entry->second, headerLineText(header, key));
}

std::vector<double> headerNumbersPerGyro(const HeaderParameters& header, const std::string& key,
                                         int gyroCount) {
    return perGyro(headerNumberList(header, key), gyroCount, headerLineText(header, key));
}

HeaderParameters readHeaderParameters(const std::string& path) {
    HeaderParameters header;
    // The header is at the top: its first MiB (a file of one endless line, or with classic
    // Mac line ends, is not read whole).
    std::string head(kMaxLineBytes, '\0');
    std::ifstream file(path, std::ios::binary);
    file.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(file.gcount()));
    if (hasCrLineEnds(head)) {
        crToLf(head.data(), head.size());
    }
    std::istringstream in(head);
    std::string line;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) {
        const auto eq = line.find('=');
        if (eq == std::string::npos) {
            continue;
        }
        std::string key = line.substr(1, eq - 1);
        key.erase(0, key.find_first_not_of(' '));
        key.erase(key.find_last_not_of(' ') + 1);
        std::string value = line.substr(eq + 1);
        value.erase(value.find_last_not_of("\r") + 1);
        header[key] = value;
    }
    return header;
}

std::vector<std::string> noiseHeaderLines(const GyroArrayModel& array) {
    std::vector<double> arw;
    std::vector<double> rrw;
    for (const GyroNoise& g : array.gyros()) {
        arw.push_back(units::arwToDegPerSqrtHour(g.arwDpsPerSqrtHz));
        rrw.push_back(units::rrwToDegPerHourPerSqrtHour(g.rrwDpsPerSqrtS));
    }
    std::vector<std::string> lines = {std::string(kArwHeaderKey) + "=" + joinNumbers(arw),
                                      std::string(kRrwHeaderKey) + "=" + joinNumbers(rrw)};
    if (array.hasCorrelation()) {
        const Eigen::MatrixXd c = array.arwCorrelation();
        std::vector<double> upper;
        for (Eigen::Index i = 0; i < c.rows(); ++i) {
            for (Eigen::Index j = i + 1; j < c.cols(); ++j) {
                upper.push_back(c(i, j));
            }
        }
        lines.push_back(std::string(kCorrelationHeaderKey) + "=" + joinNumbers(upper));
    }
    return lines;
}

Eigen::MatrixXd correlationFromUpperTriangle(const std::vector<double>& upper, int gyroCount) {
    const auto expected = static_cast<std::size_t>(gyroCount * (gyroCount - 1) / 2);
    if (upper.size() != expected) {
        throw std::invalid_argument(std::string(kCorrelationHeaderKey) + " has " +
                                    std::to_string(upper.size()) + " values, expected " +
                                    std::to_string(expected) + " for " + std::to_string(gyroCount) +
                                    " gyros");
    }
    Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(gyroCount, gyroCount);
    std::size_t k = 0;
    for (int i = 0; i < gyroCount; ++i) {
        for (int j = i + 1; j < gyroCount; ++j) {
            correlation(i, j) = correlation(j, i) = upper[k++];
        }
    }
    return correlation;
}

Eigen::MatrixXd correlationFromHeader(const HeaderParameters& header, int gyroCount) {
    try {
        return correlationFromUpperTriangle(headerNumberList(header, kCorrelationHeaderKey),
                                            gyroCount);
    } catch (const std::invalid_argument& error) {
        const std::string message = error.what();
        const std::string key = kCorrelationHeaderKey;
        throw std::invalid_argument(message.starts_with(key)
                                        ? headerLineText(header, key) + message.substr(key.size())
                                        : message);
    }
}

std::optional<NoiseParameters> noiseFromHeader(const HeaderParameters& header, int gyroCount) {
    const auto arw = header.find(kArwHeaderKey);
    const auto rrw = header.find(kRrwHeaderKey);
    if (arw == header.end() && rrw == header.end()) {
        return std::nullopt;
    }
    if (arw == header.end() || rrw == header.end()) {
        throw std::invalid_argument(
            std::string("the header has ") + (arw == header.end() ? kRrwHeaderKey : kArwHeaderKey) +
            " but no " + (arw == header.end() ? kArwHeaderKey : kRrwHeaderKey));
    }
    NoiseParameters noise;
    noise.arwDegPerSqrtHour = headerNumbersPerGyro(header, kArwHeaderKey, gyroCount);
    noise.rrwDegPerHourPerSqrtHour = headerNumbersPerGyro(header, kRrwHeaderKey, gyroCount);
    if (header.count(kCorrelationHeaderKey) > 0) {
        noise.arwCorrelation = correlationFromHeader(header, gyroCount);
    }
    return noise;
}

} // namespace vgyro
