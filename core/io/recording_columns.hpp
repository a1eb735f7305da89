#pragma once
// What CSV and MAT files share about a recording's columns: the column names vgyro
// writes, the channel names read back from them, which column plays which role, and the
// sample rate and timing checks of a time column.

#include "core/io/csv_reader.hpp"
#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vgyro {

// "time_s", "<channel>_dps" per gyro, then "reference_dps" when there is a reference.
// Throws std::invalid_argument for a channel name that would read back as the time or
// reference column.
std::vector<std::string> recordingColumnNames(const Recording& recording);

// The channel name of a gyro column: its name without the "_dps" unit, or "gyro<i+1>"
// when the column has no name.
std::string channelNameFromColumn(const std::string& columnName, std::size_t gyroIndex);

// The role (time, reference, gyro) each column of a file plays, each column at most one.
// Errors go to the reader's fail, which throws the reader's own error type.
class ColumnRoles {
public:
    // Throws for message; ColumnRoles throws std::logic_error should it return.
    using Fail = std::function<void(const std::string& message)>;
    // The 0-based column ref names; fails for a ref that names none.
    using Find = std::function<std::size_t(const ColumnRef& ref)>;

    // names: one per column, or empty when the columns have no names.
    ColumnRoles(std::vector<std::string> names, std::size_t columnCount, Fail fail);

    std::size_t columnCount() const { return roles_.size(); }
    const std::vector<std::string>& names() const { return names_; }

    // "column 3", or "column 3 ('<name>')" when the columns have names.
    std::string describe(std::size_t column) const;
    [[noreturn]] void fail(const std::string& message) const;

    // Gives column (0-based) the role and returns it; fails when it has a role already.
    std::size_t claim(std::size_t column, const std::string& role);
    // claim(find(ref)) for a ColumnRef, nothing for DetectColumn and NoColumn.
    std::optional<std::size_t> claimGiven(const ColumnChoice& choice, const std::string& role,
                                          const Find& find);
    // Claims the one column without a role whose name matches, if any; fails for several.
    std::optional<std::size_t> claimDetected(bool (*matches)(std::string_view),
                                             const std::string& role);
    // The columns without a role, in order.
    std::vector<std::size_t> unclaimed() const;

private:
    std::vector<std::string> names_;
    std::vector<std::string> roles_; // role of each column, empty when unused
    Fail fail_;
};

// Which column of a file plays which role, 0-based.
struct ColumnSelection {
    std::optional<std::size_t> time;
    std::optional<std::size_t> reference;
    std::vector<std::size_t> gyros;
};

// 0-based column indices as 1-based ones, for reports.
std::vector<std::size_t> oneBased(const std::vector<std::size_t>& columns);
std::optional<std::size_t> oneBased(std::optional<std::size_t> column);

// Per gyro channel, value_dps = raw * scale + offset. scale and offset each hold nothing
// (the raw value unchanged), one value for every channel, or one value per channel.
// The reason they do not fit gyroCount channels or are not finite, if any; readers
// prefix the file name.
std::optional<std::string> calibrationProblem(const std::vector<double>& scale,
                                              const std::vector<double>& offset,
                                              std::size_t gyroCount);
// Applies scale and offset (which have no calibrationProblem) to the N x K rates in place.
void applyCalibration(Eigen::MatrixXd& ratesDps, const std::vector<double>& scale,
                      const std::vector<double>& offset);

struct TimingFindings {
    double fsHz = 0.0;
    bool fsEstimated = false;          // fs came from the median time step
    std::size_t gaps = 0;              // steps > 1.5 T
    std::size_t nonMonotonicSteps = 0; // steps <= 0
    double maxJitterS = 0.0;           // max |dt - T| over the other steps
};

// The reason the time stamps cannot give a sample rate; readers prefix the file name.
class TimingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The sample rate (givenFsHz, else 1 / median step) and the time stamps' irregularities.
// Throws TimingError for fewer than 2 stamps without givenFsHz, a median step <= 0, or a
// givenFsHz more than 1 % away from the median step's rate.
TimingFindings analyseTiming(const Eigen::VectorXd& timeS, std::optional<double> givenFsHz);

} // namespace vgyro
