#include "ui/source/column_mapping.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace vgyro::ui {

namespace {

constexpr std::array kRoles = {ColumnRole::Ignore, ColumnRole::Time, ColumnRole::Reference,
                               ColumnRole::Gyro};

// The one column with the role, 1-based, or NoColumn.
ColumnChoice singleColumn(const std::vector<ColumnRole>& roles, ColumnRole role, const char* what) {
    ColumnChoice choice = NoColumn{};
    for (std::size_t c = 0; c < roles.size(); ++c) {
        if (roles[c] != role) {
            continue;
        }
        if (std::holds_alternative<ColumnRef>(choice)) {
            throw std::invalid_argument(std::string("only one column can be the ") + what +
                                        " (columns " +
                                        std::to_string(std::get<ColumnRef>(choice).index()) +
                                        " and " + std::to_string(c + 1) + ")");
        }
        choice = ColumnRef::byIndex(c + 1);
    }
    return choice;
}

} // namespace

CsvReadOptions csvReadOptions(const ColumnMapping& mapping) {
    if (mapping.format != ColumnMapping::Format::Csv) {
        throw std::invalid_argument("the column mapping is for a .mat file, not for text");
    }
    CsvReadOptions options;
    options.delimiter = mapping.delimiter;
    options.hasHeader = mapping.hasHeader;
    options.commentPrefix = mapping.commentPrefix;
    options.timeColumn = singleColumn(mapping.roles, ColumnRole::Time, "time");
    options.referenceColumn = singleColumn(mapping.roles, ColumnRole::Reference, "reference");
    for (std::size_t c = 0; c < mapping.roles.size(); ++c) {
        if (mapping.roles[c] == ColumnRole::Gyro) {
            options.gyroColumns.push_back(ColumnRef::byIndex(c + 1));
        }
    }
    if (options.gyroColumns.empty()) {
        // The reader takes an empty list as "every other column": say what the user chose.
        throw std::invalid_argument("at least 2 gyro columns needed, found 0");
    }
    options.fsHz = mapping.fsHz;
    options.scale = mapping.scale;
    options.offset = mapping.offset;
    options.badLines = mapping.skipBadLines ? CsvReadOptions::BadLinePolicy::Skip
                                            : CsvReadOptions::BadLinePolicy::Fail;
    options.segment = mapping.segment;
    return options;
}

MatReadOptions matReadOptions(const ColumnMapping& mapping) {
    if (mapping.format != ColumnMapping::Format::Mat) {
        throw std::invalid_argument("the column mapping is for a text file, not for .mat");
    }
    MatReadOptions options;
    options.variable = mapping.matVariable;
    options.orientation = mapping.orientation;
    options.fsHz = mapping.fsHz;
    options.scale = mapping.scale;
    options.offset = mapping.offset;
    return options;
}

std::vector<ColumnRole> detectedRoles(const CsvLayout& layout) {
    std::vector<ColumnRole> roles(layout.columnCount, ColumnRole::Gyro);
    const auto claimFirst = [&](bool (*matches)(std::string_view), ColumnRole role) {
        for (std::size_t c = 0; c < layout.columnNames.size() && c < roles.size(); ++c) {
            if (roles[c] == ColumnRole::Gyro && matches(layout.columnNames[c])) {
                roles[c] = role;
                return;
            }
        }
    };
    claimFirst(looksLikeTimeColumn, ColumnRole::Time);
    claimFirst(looksLikeReferenceColumn, ColumnRole::Reference);
    return roles;
}

ColumnMapping detectedCsvMapping(const CsvLayout& layout, const std::string& commentPrefix) {
    ColumnMapping mapping;
    mapping.delimiter = layout.delimiter;
    mapping.hasHeader = layout.hasHeader;
    mapping.commentPrefix = commentPrefix;
    mapping.roles = detectedRoles(layout);
    return mapping;
}

const char* columnRoleLabel(ColumnRole role) {
    switch (role) {
    case ColumnRole::Time:
        return "Time [s]";
    case ColumnRole::Reference:
        return "Reference [deg/s]";
    case ColumnRole::Gyro:
        return "Gyro [deg/s]";
    case ColumnRole::Ignore:
        break;
    }
    return "Ignore";
}

const char* columnRoleName(ColumnRole role) {
    switch (role) {
    case ColumnRole::Time:
        return "time";
    case ColumnRole::Reference:
        return "reference";
    case ColumnRole::Gyro:
        return "gyro";
    case ColumnRole::Ignore:
        break;
    }
    return "ignore";
}

std::optional<ColumnRole> columnRoleFromName(std::string_view name) {
    const auto match = std::find_if(kRoles.begin(), kRoles.end(),
                                    [name](ColumnRole r) { return columnRoleName(r) == name; });
    return match == kRoles.end() ? std::nullopt : std::optional(*match);
}

} // namespace vgyro::ui
