#pragma once
// Writing sample data as CSV that readCsvFile reads back bit-exactly: shortest round-trip
// numbers, "# " comment lines, one header row, written atomically.

#include "core/model/recording.hpp"

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

namespace vgyro {

// A view of one output column: a vector, or one row of a matrix (a gyro channel of
// Recording::ratesDps). The data must outlive the column.
class CsvColumn {
public:
    CsvColumn(std::string header, const Eigen::VectorXd& values);
    CsvColumn(std::string header, const Eigen::MatrixXd& matrix, Eigen::Index row);
    // A view of a temporary would dangle.
    CsvColumn(std::string header, Eigen::VectorXd&& values) = delete;
    CsvColumn(std::string header, Eigen::MatrixXd&& matrix, Eigen::Index row) = delete;

    const std::string& header() const { return header_; }
    const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>& values() const {
        return values_;
    }

private:
    std::string header_;
    Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>> values_;
};

// Comment lines (each written as "# line"), the header row, then one row per sample.
// Throws std::invalid_argument for no columns, columns of different lengths, non-finite
// values (the reader would reject them) or multi-line comments and headers.
void writeColumnsCsv(std::ostream& out, const std::vector<std::string>& commentLines,
                     const std::vector<CsvColumn>& columns);
// The same into a file through AtomicFileWriter: on any error the file keeps its old content.
void writeColumnsCsv(const std::string& path, const std::vector<std::string>& commentLines,
                     const std::vector<CsvColumn>& columns);

// "# provenance: ...", "# fs_hz=<fs>", the caller's comment lines, then the columns
// time_s, <channel>_dps..., reference_dps (when there is a reference).
void writeRecordingCsv(const std::string& path, const Recording& recording,
                       const std::vector<std::string>& commentLines);

} // namespace vgyro
