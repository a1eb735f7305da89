#include "ui/source/mapping_json.hpp"

#include "ui/json/json_array.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace vgyro::ui {

namespace {

const std::array<std::pair<MatOrientation, const char*>, 3> kOrientations = {
    {{MatOrientation::Auto, "auto"},
     {MatOrientation::SamplesInRows, "rows"},
     {MatOrientation::SamplesInColumns, "columns"}}};

void readCsvFields(const JsonFields& json, ColumnMapping& mapping) {
    const auto delimiter = delimiterFromName(json.text(QStringLiteral("delimiter")).toStdString());
    if (!delimiter) {
        json.fail(QStringLiteral("delimiter"),
                  QStringLiteral("\"comma\", \"semicolon\", \"tab\" or \"whitespace\""));
    }
    mapping.delimiter = *delimiter;
    mapping.hasHeader = json.boolean(QStringLiteral("header"));
    mapping.commentPrefix = json.text(QStringLiteral("comment")).toStdString();
    for (const QString& name : json.textList(QStringLiteral("roles"))) {
        const auto role = columnRoleFromName(name.toStdString());
        if (!role) {
            json.fail(QStringLiteral("roles"),
                      QStringLiteral("\"time\", \"reference\", \"gyro\" or \"ignore\" for each "
                                     "column, got \"%1\"")
                          .arg(name));
        }
        mapping.roles.push_back(*role);
    }
    mapping.skipBadLines = json.boolean(QStringLiteral("skip_bad_lines"));
    if (json.has(QStringLiteral("segment"))) {
        mapping.segment =
            json.wholeNumberIn(QStringLiteral("segment"), 1, std::numeric_limits<int>::max());
    }
}

void readMatFields(const JsonFields& json, ColumnMapping& mapping) {
    if (json.has(QStringLiteral("variable"))) {
        mapping.matVariable = json.text(QStringLiteral("variable")).toStdString();
    }
    const QString orientation = json.text(QStringLiteral("orientation"));
    const auto* match = std::find_if(kOrientations.begin(), kOrientations.end(),
                                     [&](const auto& o) { return orientation == o.second; });
    if (match == kOrientations.end()) {
        json.fail(QStringLiteral("orientation"),
                  QStringLiteral("\"auto\", \"rows\" or \"columns\""));
    }
    mapping.orientation = match->first;
}

} // namespace

QJsonObject columnMappingToJsonObject(const ColumnMapping& mapping) {
    QJsonObject json;
    if (mapping.format == ColumnMapping::Format::Csv) {
        json[QStringLiteral("format")] = QStringLiteral("csv");
        json[QStringLiteral("delimiter")] = QString::fromLatin1(delimiterName(mapping.delimiter));
        json[QStringLiteral("header")] = mapping.hasHeader;
        json[QStringLiteral("comment")] = QString::fromStdString(mapping.commentPrefix);
        QJsonArray roles;
        for (const ColumnRole role : mapping.roles) {
            roles.append(QString::fromLatin1(columnRoleName(role)));
        }
        json[QStringLiteral("roles")] = roles;
        json[QStringLiteral("skip_bad_lines")] = mapping.skipBadLines;
        if (mapping.segment) {
            json[QStringLiteral("segment")] = *mapping.segment;
        }
    } else {
        json[QStringLiteral("format")] = QStringLiteral("mat");
        if (mapping.matVariable) {
            json[QStringLiteral("variable")] = QString::fromStdString(*mapping.matVariable);
        }
        for (const auto& [orientation, name] : kOrientations) {
            if (orientation == mapping.orientation) {
                json[QStringLiteral("orientation")] = QString::fromLatin1(name);
            }
        }
    }
    if (mapping.fsHz) {
        json[QStringLiteral("fs_hz")] = *mapping.fsHz;
    }
    json[QStringLiteral("scale")] = jsonArray(mapping.scale);
    json[QStringLiteral("offset")] = jsonArray(mapping.offset);
    return json;
}

ColumnMapping columnMappingFromJson(const JsonFields& json) {
    ColumnMapping mapping;
    const QString format = json.text(QStringLiteral("format"));
    if (format == QLatin1String("csv")) {
        readCsvFields(json, mapping);
    } else if (format == QLatin1String("mat")) {
        mapping.format = ColumnMapping::Format::Mat;
        readMatFields(json, mapping);
    } else {
        json.fail(QStringLiteral("format"), QStringLiteral("\"csv\" or \"mat\""));
    }
    if (json.has(QStringLiteral("fs_hz"))) {
        mapping.fsHz = json.number(QStringLiteral("fs_hz"));
        if (!(*mapping.fsHz > 0.0)) {
            json.fail(QStringLiteral("fs_hz"), QStringLiteral("a sample rate > 0 Hz"));
        }
    }
    mapping.scale = json.numberList(QStringLiteral("scale"));
    mapping.offset = json.numberList(QStringLiteral("offset"));
    return mapping;
}

QByteArray columnMappingToJson(const ColumnMapping& mapping) {
    return QJsonDocument(columnMappingToJsonObject(mapping)).toJson(QJsonDocument::Compact);
}

ColumnMapping columnMappingFromJson(const QByteArray& json, const QString& sourceName) {
    const QJsonDocument document = QJsonDocument::fromJson(json);
    if (!document.isObject()) {
        throw JsonFieldError(
            (sourceName + QStringLiteral(": expected a column mapping (a JSON object)"))
                .toStdString());
    }
    return columnMappingFromJson(JsonFields(document.object(), sourceName, QString()));
}

} // namespace vgyro::ui
