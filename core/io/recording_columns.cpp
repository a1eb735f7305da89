#include "core/io/recording_columns.hpp"

#include "core/io/csv_reader.hpp"
#include "core/io/text_format.hpp"
#include "core/model/huge_pages.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>
#include <variant>

namespace vgyro {
namespace {

constexpr double kFsRelativeTolerance = 0.01; // given fs vs. median time step
constexpr double kGapFactor = 1.5;            // a step > 1.5 T is a gap
constexpr std::string_view kRateSuffix = "_dps";

double medianStepS(const Eigen::VectorXd& timeS) {
    // On huge pages: at 4 KiB a page, faulting in this copy of an overnight recording's steps
    // (69 MB) took longer than the selection.
    Eigen::VectorXd steps = hugePagedVector(timeS.size() - 1);
    steps = timeS.tail(timeS.size() - 1) - timeS.head(timeS.size() - 1);
    double* const middle = steps.data() + steps.size() / 2;
    std::nth_element(steps.data(), middle, steps.data() + steps.size());
    return *middle;
}

std::optional<std::string> valuesProblem(const std::vector<double>& values, const char* what,
                                         std::size_t gyroCount) {
    if (values.size() > 1 && values.size() != gyroCount) {
        return std::to_string(values.size()) + " " + what + " values given for " +
               std::to_string(gyroCount) + " gyro channels";
    }
    if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
        return std::string(what) + " values must be finite";
    }
    return std::nullopt;
}

// values as one per channel (an empty list stays empty).
Eigen::ArrayXd perChannel(const std::vector<double>& values, Eigen::Index channels) {
    if (values.size() == 1) {
        return Eigen::ArrayXd::Constant(channels, values.front());
    }
    return Eigen::Map<const Eigen::ArrayXd>(values.data(),
                                            static_cast<Eigen::Index>(values.size()));
}

} // namespace

std::optional<std::string> calibrationProblem(const std::vector<double>& scale,
                                              const std::vector<double>& offset,
                                              std::size_t gyroCount) {
    if (auto problem = valuesProblem(scale, "scale", gyroCount)) {
        return problem;
    }
    return valuesProblem(offset, "offset", gyroCount);
}

void applyCalibration(Eigen::MatrixXd& ratesDps, const std::vector<double>& scale,
                      const std::vector<double>& offset) {
    // Column by column, in place: a copy of the rates would double the memory of a large file.
    if (!scale.empty()) {
        ratesDps.array().colwise() *= perChannel(scale, ratesDps.rows());
    }
    if (!offset.empty()) {
        ratesDps.array().colwise() += perChannel(offset, ratesDps.rows());
    }
}

std::vector<std::string> recordingColumnNames(const Recording& recording) {
    const std::vector<std::string> channels =
        recording.channelNames.empty() ? Recording::defaultChannelNames(recording.gyroCount())
                                       : recording.channelNames;
    std::vector<std::string> names = {"time_s"};
    for (const std::string& channel : channels) {
        std::string name = channel + std::string(kRateSuffix);
        // A gyro named like the time or reference column would not read back as a gyro.
        if (looksLikeTimeColumn(name) || looksLikeReferenceColumn(name)) {
            throw std::invalid_argument("channel header '" + name +
                                        "' would be read back as a time or reference column");
        }
        names.push_back(std::move(name));
    }
    if (recording.referenceDps) {
        names.emplace_back("reference_dps");
    }
    return names;
}

std::string channelNameFromColumn(const std::string& columnName, std::size_t gyroIndex) {
    std::string name = columnName;
    // The unit belongs to the file's column, not to the channel name.
    if (name.size() > kRateSuffix.size() && name.ends_with(kRateSuffix)) {
        name.resize(name.size() - kRateSuffix.size());
    }
    return name.empty() ? "gyro" + std::to_string(gyroIndex + 1) : name;
}

ColumnRoles::ColumnRoles(std::vector<std::string> names, std::size_t columnCount, Fail fail)
    : names_(std::move(names))
    , roles_(columnCount)
    , fail_(std::move(fail)) {}

std::string ColumnRoles::describe(std::size_t column) const {
    const std::string text = "column " + std::to_string(column + 1);
    return names_.empty() ? text : text + " ('" + names_[column] + "')";
}

void ColumnRoles::fail(const std::string& message) const {
    fail_(message);
    throw std::logic_error("ColumnRoles: fail returned for: " + message);
}

std::size_t ColumnRoles::claim(std::size_t column, const std::string& role) {
    if (!roles_[column].empty()) {
        fail(describe(column) + " is selected as " + roles_[column] + " and as " + role);
    }
    roles_[column] = role;
    return column;
}

std::optional<std::size_t> ColumnRoles::claimGiven(const ColumnChoice& choice,
                                                   const std::string& role, const Find& find) {
    if (const auto* ref = std::get_if<ColumnRef>(&choice)) {
        return claim(find(*ref), role);
    }
    return std::nullopt;
}

std::optional<std::size_t> ColumnRoles::claimDetected(bool (*matches)(std::string_view),
                                                      const std::string& role) {
    std::vector<std::size_t> candidates;
    for (std::size_t c = 0; c < names_.size(); ++c) {
        if (roles_[c].empty() && matches(names_[c])) {
            candidates.push_back(c);
        }
    }
    if (candidates.size() > 1) {
        fail("several " + role + " columns: " + describe(candidates[0]) + " and " +
             describe(candidates[1]) + " (choose one in the options)");
    }
    if (candidates.empty()) {
        return std::nullopt;
    }
    return claim(candidates.front(), role);
}

std::vector<std::size_t> ColumnRoles::unclaimed() const {
    std::vector<std::size_t> columns;
    for (std::size_t c = 0; c < roles_.size(); ++c) {
        if (roles_[c].empty()) {
            columns.push_back(c);
        }
    }
    return columns;
}

std::vector<std::size_t> oneBased(const std::vector<std::size_t>& columns) {
    std::vector<std::size_t> result;
    for (const std::size_t c : columns) {
        result.push_back(c + 1);
    }
    return result;
}

std::optional<std::size_t> oneBased(std::optional<std::size_t> column) {
    return column ? std::optional<std::size_t>(*column + 1) : std::nullopt;
}

TimingFindings analyseTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz) {
    TimingFindings findings;
    if (timeS.size() < 2) {
        if (!givenFsHz) {
            throw TimingError("at least 2 samples needed to estimate the sample rate (use fs)");
        }
        findings.fsHz = *givenFsHz;
        return findings;
    }
    const double medianS = medianStepS(timeS);
    if (!(medianS > 0.0)) {
        throw TimingError("cannot use the time stamps: their median step is " +
                          shortestNumberText(medianS) + " s");
    }
    if (givenFsHz) {
        if (std::abs(medianS * *givenFsHz - 1.0) > kFsRelativeTolerance) {
            throw TimingError("the time stamps' median step of " + shortestNumberText(medianS) +
                              " s (" + shortestNumberText(1.0 / medianS) +
                              " Hz) disagrees with the sample rate of " +
                              shortestNumberText(*givenFsHz) + " Hz");
        }
        findings.fsHz = *givenFsHz;
    } else {
        findings.fsHz = 1.0 / medianS;
        findings.fsEstimated = true;
    }
    const double periodS = 1.0 / findings.fsHz;
    for (Eigen::Index k = 0; k + 1 < timeS.size(); ++k) {
        const double stepS = timeS[k + 1] - timeS[k];
        if (!(stepS > 0.0)) {
            ++findings.nonMonotonicSteps;
        } else if (stepS > kGapFactor * periodS) {
            ++findings.gaps;
        } else {
            findings.maxJitterS = std::max(findings.maxJitterS, std::abs(stepS - periodS));
        }
    }
    return findings;
}

} // namespace vgyro
