#pragma once
// An array's noise parameters in a recording's header: vgyro writes "# key=value" comment
// lines at the top of the files it simulates, and reads them back so a file carries the
// parameters it was made with.

#include "core/model/gyro_array.hpp"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// "# key=value" lines at the top of a text file, keyed by name (blanks around the key
// trimmed). Reading stops at the first line that is not a comment, and after the first MiB
// (kMaxLineBytes); a file that cannot be opened or is not text has none.
using HeaderParameters = std::map<std::string, std::string>;
HeaderParameters readHeaderParameters(const std::string& path);

inline constexpr const char* kArwHeaderKey = "arw_deg_per_sqrt_h";
inline constexpr const char* kRrwHeaderKey = "rrw_deg_per_h_per_sqrt_h";
// The upper triangle of the ARW correlation matrix, row by row.
inline constexpr const char* kCorrelationHeaderKey = "arw_correlation";

// Noise parameters in data-sheet units, one value per gyro.
struct NoiseParameters {
    std::vector<double> arwDegPerSqrtHour;
    std::vector<double> rrwDegPerHourPerSqrtHour;
    std::optional<Eigen::MatrixXd> arwCorrelation;
};

// "header line '# key=value'", the way errors name a header value.
std::string headerLineText(const HeaderParameters& header, const std::string& key);
// The comma-separated numbers of a header value; one per gyro expands to gyroCount. Throws
// std::invalid_argument naming the header line (headerLineText).
std::vector<double> headerNumberList(const HeaderParameters& header, const std::string& key);
std::vector<double> headerNumbersPerGyro(const HeaderParameters& header, const std::string& key,
                                         int gyroCount);
// The ARW correlation matrix of the kCorrelationHeaderKey line; errors name the line.
Eigen::MatrixXd correlationFromHeader(const HeaderParameters& header, int gyroCount);

// The header lines (without "# ") that store the array's noise; numbers in their shortest
// round-trip form.
std::vector<std::string> noiseHeaderLines(const GyroArrayModel& array);

// The noise of gyroCount gyros from the header: nullopt when it has neither ARW nor RRW.
// One value stands for all gyros. Throws std::invalid_argument naming the line when only one
// of ARW and RRW is there, a value is not a number, or the count fits neither 1 nor N (nor
// N (N - 1) / 2 for the correlation).
std::optional<NoiseParameters> noiseFromHeader(const HeaderParameters& header, int gyroCount);

// The upper triangle (row by row, N (N - 1) / 2 values) as a symmetric unit-diagonal matrix.
// Throws std::invalid_argument for a wrong count.
Eigen::MatrixXd correlationFromUpperTriangle(const std::vector<double>& upper, int gyroCount);

} // namespace vgyro
