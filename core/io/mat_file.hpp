#pragma once
// Reading and writing gyro-array recordings as MATLAB MAT files (v4, v5, v7 compressed and,
// when matio was built with HDF5, v7.3) through matio.
//
// A recording is read from one real numeric matrix, or from a Simulink-style struct with
// time and values fields. The matrix holds one signal column per time series, whatever
// way round it is stored: "column c" below always means the c-th signal (1-based, as in
// CsvReadOptions), which is row c of a matrix stored with samples in columns (Simulink's
// "To File" layout, row 1 = time).

#include "core/io/csv_reader.hpp"
#include "core/model/recording.hpp"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vgyro {

// What a variable can be in a recording, by its shape and name as readMatFile detects it:
// a signal matrix (at least 2 x 2), or a vector named like a time or reference column
// ("t", "time_s", "ref", "true_rate"...). A column-mapping dialog can offer these.
enum class MatRole { None, Signals, Time, Reference };

struct MatVariableInfo {
    std::string name;                    // "x", or "s.field" for a field of struct s
    std::string className;               // "double", "int16", "char", "struct", ...
    std::vector<std::size_t> dimensions; // MATLAB's size()
    bool isRealNumeric = false;          // real, non-sparse, non-logical numbers
    MatRole role = MatRole::None;
};

// A problem with a MAT file or with the options against it. what() is
// "FILE: variable 'x': message", without the variable part when there is none.
class MatError : public std::runtime_error {
public:
    MatError(std::string file, std::string variable, const std::string& message);
    const std::string& file() const { return file_; }
    const std::string& variable() const { return variable_; }

private:
    std::string file_;
    std::string variable_;
};

// Every variable in the file and the fields of its scalar structs, in file order.
// Throws MatError when the file is missing or not a MAT file matio can read.
std::vector<MatVariableInfo> listMatVariables(const std::string& path);

enum class MatOrientation {
    Auto,             // samples along the longer dimension
    SamplesInRows,    // K x C: one sample per row
    SamplesInColumns, // C x K: one sample per column (Simulink "To File")
};

struct MatReadOptions {
    // A variable or struct field ("s.signals.values"). nullopt: the only real numeric 2-D
    // variable with at least 2 rows and 2 columns, the only struct with time and values
    // fields (time + signals.values, or Time + Data), or the only struct with one such
    // matrix field. Vectors beside the matrix (top-level variables, or fields of the same
    // struct) named like time or reference columns, or named by timeColumn and
    // referenceColumn, join it as columns named after them: {t, gyro, ref} reads as one
    // recording with its time and reference.
    std::optional<std::string> variable;
    MatOrientation orientation = MatOrientation::Auto;
    // Used when timeColumn is DetectColumn. true: column 1 is time (Simulink layout);
    // false: there is no time column. nullopt: from the column names when the file has
    // them ("<variable>_columns", as writeMatFile writes), else column 1 is time when it
    // is strictly increasing and no other column is.
    std::optional<bool> simulinkLayout;
    // As in CsvReadOptions; a name is a column of "<variable>_columns" or a vector beside
    // the matrix.
    ColumnChoice timeColumn = DetectColumn{};
    ColumnChoice referenceColumn = DetectColumn{};
    std::vector<ColumnRef> gyroColumns; // empty: every column not used as time or reference
    // nullopt: a scalar "fs_hz" variable in the file, else 1 / median time step.
    std::optional<double> fsHz;
    // As in CsvReadOptions: value_dps = raw * scale + offset, one value or one per channel.
    std::vector<double> scale;
    std::vector<double> offset;
};

struct MatReport {
    std::string variable;                       // the variable read
    bool samplesInRows = true;                  // how the matrix was stored
    std::vector<std::string> columnNames;       // empty when the file names none
    std::optional<std::size_t> timeColumn;      // 1-based
    std::optional<std::size_t> referenceColumn; // 1-based
    std::vector<std::size_t> gyroColumns;       // 1-based, in channel order
    double fsHz = 0.0;
    bool fsEstimated = false;
    std::size_t timeGaps = 0; // time steps > 1.5 T
    double maxTimeJitterS = 0.0;
};

struct MatReadResult {
    Recording recording;
    MatReport report;
};

// Numeric classes are converted to double. Throws MatError naming the file and variable
// for anything that is not a real numeric matrix, an unknown or ambiguous variable, bad
// column choices or time stamps; provenance is "mat:" + path + ":" + variable.
MatReadResult readMatFile(const std::string& path, const MatReadOptions& options);

enum class MatVersion { V5, V7Compressed };

struct MatWriteOptions {
    std::string variable = "vgyro";
    MatVersion version = MatVersion::V7Compressed;
};

// Writes the K x C double matrix <variable> with one sample per row and the columns
// time_s, <channel>_dps..., reference_dps (when there is one); the char row
// "<variable>_columns" with those names comma-separated; and the scalar "fs_hz".
// Written to a temporary file next to path and renamed: on any error path keeps its old
// content and no temporary file remains.
void writeMatFile(const std::string& path, const Recording& recording,
                  const MatWriteOptions& options = {});

} // namespace vgyro
