#include "core/io/csv_writer.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/recording_columns.hpp"
#include "core/io/text_format.hpp"

#include <charconv>
#include <stdexcept>

namespace vgyro {
namespace {

// Rows are formatted into a block this large before it goes to the stream.
constexpr std::size_t kBlockBytes = 1U << 20U;

void checkColumns(const std::vector<std::string>& commentLines,
                  const std::vector<CsvColumn>& columns) {
    for (const std::string& line : commentLines) {
        requireSingleLine(line, "comment line");
    }
    if (columns.empty()) {
        throw std::invalid_argument("CSV output needs at least one column");
    }
    const Eigen::Index rowCount = columns.front().values().size();
    for (const CsvColumn& column : columns) {
        requireSingleLine(column.header(), "column header");
        if (column.values().size() != rowCount) {
            throw std::invalid_argument("column '" + column.header() + "' has " +
                                        std::to_string(column.values().size()) +
                                        " values, column '" + columns.front().header() + "' has " +
                                        std::to_string(rowCount));
        }
        if (!column.values().allFinite()) {
            throw std::invalid_argument("column '" + column.header() +
                                        "' contains NaN or infinite values");
        }
    }
}

Eigen::Index checkedRow(const Eigen::MatrixXd& matrix, Eigen::Index row) {
    if (row < 0 || row >= matrix.rows()) {
        throw std::out_of_range("row " + std::to_string(row) + " of a matrix with " +
                                std::to_string(matrix.rows()) + " rows");
    }
    return row;
}

} // namespace

CsvColumn::CsvColumn(std::string header, const Eigen::VectorXd& values)
    : header_(std::move(header))
    , values_(values.data(), values.size(), Eigen::InnerStride<>(1)) {}

CsvColumn::CsvColumn(std::string header, const Eigen::MatrixXd& matrix, Eigen::Index row)
    : header_(std::move(header))
    , values_(matrix.data() + checkedRow(matrix, row), matrix.cols(),
              Eigen::InnerStride<>(matrix.rows())) {}

void writeColumnsCsv(std::ostream& out, const std::vector<std::string>& commentLines,
                     const std::vector<CsvColumn>& columns) {
    checkColumns(commentLines, columns);
    for (const std::string& line : commentLines) {
        out << "# " << line << '\n';
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
        out << (c == 0 ? "" : ",") << csvField(columns[c].header());
    }
    out << '\n';

    const std::size_t rowBytesMax = columns.size() * (kMaxShortestNumberChars + 1);
    std::string block(kBlockBytes + rowBytesMax, '\0');
    char* const blockBegin = block.data();
    char* p = blockBegin;
    const Eigen::Index rowCount = columns.front().values().size();
    for (Eigen::Index k = 0; k < rowCount; ++k) {
        for (const CsvColumn& column : columns) {
            p = std::to_chars(p, p + kMaxShortestNumberChars, column.values()[k]).ptr;
            *p++ = ',';
        }
        p[-1] = '\n'; // the last separator ends the row
        if (static_cast<std::size_t>(p - blockBegin) >= kBlockBytes) {
            out.write(blockBegin, p - blockBegin);
            p = blockBegin;
        }
    }
    out.write(blockBegin, p - blockBegin);
}

void writeColumnsCsv(const std::string& path, const std::vector<std::string>& commentLines,
                     const std::vector<CsvColumn>& columns) {
    writeFileAtomically(path,
                        [&](std::ostream& out) { writeColumnsCsv(out, commentLines, columns); });
}

void writeRecordingCsv(const std::string& path, const Recording& recording,
                       const std::vector<std::string>& commentLines) {
    recording.validate();
    std::vector<std::string> comments;
    if (!recording.provenance.empty()) {
        comments.push_back("provenance: " + recording.provenance);
    }
    comments.push_back("fs_hz=" + shortestNumberText(recording.fsHz));
    comments.insert(comments.end(), commentLines.begin(), commentLines.end());

    const std::vector<std::string> names = recordingColumnNames(recording);
    std::vector<CsvColumn> columns;
    Eigen::VectorXd scratch;
    columns.emplace_back(names.front(), recording.timeS.valuesIn(scratch));
    for (Eigen::Index i = 0; i < recording.ratesDps.rows(); ++i) {
        columns.emplace_back(names[static_cast<std::size_t>(i + 1)], recording.ratesDps, i);
    }
    if (recording.referenceDps) {
        columns.emplace_back(names.back(), *recording.referenceDps);
    }
    writeColumnsCsv(path, comments, columns);
}

} // namespace vgyro
