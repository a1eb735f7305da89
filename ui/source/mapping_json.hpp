#pragma once
// A column mapping as JSON, in session files ("source.mapping") and in the remembered
// mappings of QSettings.

#include "ui/json/json_fields.hpp"
#include "ui/source/column_mapping.hpp"

#include <QByteArray>
#include <QJsonObject>

namespace vgyro::ui {

QJsonObject columnMappingToJsonObject(const ColumnMapping& mapping);
// Throws JsonFieldError naming the field (with json's file name and path).
ColumnMapping columnMappingFromJson(const JsonFields& json);

// Compact JSON text, and back; errors name sourceName and the field.
QByteArray columnMappingToJson(const ColumnMapping& mapping);
ColumnMapping columnMappingFromJson(const QByteArray& json, const QString& sourceName);

} // namespace vgyro::ui
