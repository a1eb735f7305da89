#pragma once
// The reading options a user chooses for a recording in the column-mapping dialog: the
// text format and each column's role for CSV, the variable and its orientation for .mat,
// the sample rate and the calibration for both. It maps onto the core readers' options,
// so the GUI parses nothing itself.

#include "core/io/csv_reader.hpp"
#include "core/io/mat_file.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vgyro::ui {

enum class ColumnRole { Ignore, Time, Reference, Gyro };

struct ColumnMapping {
    enum class Format { Csv, Mat };
    Format format = Format::Csv;

    // Format::Csv
    Delimiter delimiter = Delimiter::Comma;
    bool hasHeader = true;
    std::string commentPrefix = "#";
    std::vector<ColumnRole> roles; // one per column, in file order
    bool skipBadLines = false;
    // The segment of a recording with board resets ("# segment N:" lines), 1-based;
    // nullopt: a file without them.
    std::optional<int> segment;

    // Format::Mat
    std::optional<std::string> matVariable; // nullopt: the reader's detection
    MatOrientation orientation = MatOrientation::Auto;

    // Both. nullopt: from the time stamps, or the file's "fs_hz" comment or variable.
    std::optional<double> fsHz;
    // value_dps = raw * scale + offset; one value for every gyro or one per gyro.
    std::vector<double> scale;
    std::vector<double> offset;

    bool operator==(const ColumnMapping&) const = default;
};

// The roles as the CSV reader's column choices (1-based positions; gyros in file order).
// Throws std::invalid_argument for a Mat mapping or more than one time or reference column.
CsvReadOptions csvReadOptions(const ColumnMapping& mapping);
// Throws std::invalid_argument for a Csv mapping.
MatReadOptions matReadOptions(const ColumnMapping& mapping);

// The roles the reader's detection gives a layout's columns: the first time-like name is
// time, the first reference-like name the reference, the rest gyros.
std::vector<ColumnRole> detectedRoles(const CsvLayout& layout);
// A Csv mapping of a layout with its detected roles.
ColumnMapping detectedCsvMapping(const CsvLayout& layout, const std::string& commentPrefix);

// "Time [s]", "Reference [deg/s]", "Gyro [deg/s]", "Ignore": what the dialog shows.
const char* columnRoleLabel(ColumnRole role);
// "time", "reference", "gyro", "ignore": what files store.
const char* columnRoleName(ColumnRole role);
// nullopt for another name.
std::optional<ColumnRole> columnRoleFromName(std::string_view name);

} // namespace vgyro::ui
