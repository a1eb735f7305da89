#include "ui/source/file_layout.hpp"

#include "ui/source/mapping_json.hpp"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSettings>
#include <algorithm>
#include <stdexcept>

namespace vgyro::ui {

namespace {

const QString kMappingsGroup = QStringLiteral("columnMappings");
const QString kLayoutKey = QStringLiteral("layout");
const QString kMappingKey = QStringLiteral("mapping");
constexpr qint64 kHeadChunkBytes = 64 << 10;

// A settings group name for a layout: layouts can be long and hold any character.
QString groupOf(const QString& layoutKey) {
    return kMappingsGroup + QLatin1Char('/') +
           QString::fromLatin1(
               QCryptographicHash::hash(layoutKey.toUtf8(), QCryptographicHash::Sha1).toHex());
}

CsvLayout csvLayoutOf(const QString& path) {
    return detectCsvLayout(readFileHead(path).text, path.toStdString(), {});
}

QString matLayoutKey(const QString& path) {
    QStringList parts{QStringLiteral("mat")};
    for (const MatVariableInfo& variable : listMatVariables(path.toStdString())) {
        const auto& dims = variable.dimensions;
        const std::size_t signalCount =
            dims.empty() ? 0 : *std::min_element(dims.begin(), dims.end());
        parts << QStringLiteral("%1(%2, %3-D, %4 signals)")
                     .arg(QString::fromStdString(variable.name),
                          QString::fromStdString(variable.className))
                     .arg(dims.size())
                     .arg(signalCount);
    }
    return parts.join(QLatin1Char(';'));
}

} // namespace

FileHead readFileHead(const QString& path, int maxLines, qint64 maxBytes) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw std::runtime_error(
            QStringLiteral("%1: cannot read: %2").arg(path, file.errorString()).toStdString());
    }
    FileHead head;
    int lines = 0;
    while (lines < maxLines && static_cast<qint64>(head.text.size()) < maxBytes) {
        const QByteArray chunk =
            file.read(std::min(kHeadChunkBytes, maxBytes - static_cast<qint64>(head.text.size())));
        if (chunk.isEmpty()) {
            head.wholeFile = true;
            return head;
        }
        head.text.append(chunk.constData(), static_cast<std::size_t>(chunk.size()));
        lines += static_cast<int>(chunk.count('\n'));
    }
    // Whole lines only, at most maxLines of them.
    std::size_t end = 0;
    for (int l = 0; l < maxLines; ++l) {
        const std::size_t newline = head.text.find('\n', end);
        if (newline == std::string::npos) {
            break;
        }
        end = newline + 1;
    }
    head.wholeFile = file.atEnd() && end == head.text.size();
    head.text.resize(end);
    return head;
}

bool isMatFile(const QString& path) {
    return QFileInfo(path).suffix().compare(QStringLiteral("mat"), Qt::CaseInsensitive) == 0;
}

QString fileLayoutKey(const QString& path) {
    if (isMatFile(path)) {
        return matLayoutKey(path);
    }
    const CsvLayout layout = csvLayoutOf(path);
    const QString delimiter = QString::fromLatin1(delimiterName(layout.delimiter));
    if (!layout.hasHeader) {
        return QStringLiteral("csv;%1;%2 columns, no header")
            .arg(delimiter)
            .arg(layout.columnCount);
    }
    QStringList names;
    for (const std::string& name : layout.columnNames) {
        names << QString::fromStdString(name);
    }
    return QStringLiteral("csv;%1;header %2").arg(delimiter, names.join(QLatin1Char('|')));
}

ColumnMapping detectedMapping(const QString& path) {
    if (isMatFile(path)) {
        listMatVariables(path.toStdString()); // a readable MAT file, or MatError
        ColumnMapping mapping;
        mapping.format = ColumnMapping::Format::Mat;
        return mapping;
    }
    return detectedCsvMapping(csvLayoutOf(path), CsvReadOptions{}.commentPrefix);
}

std::optional<ColumnMapping> MappingMemory::recall(const QString& layoutKey) {
    QSettings settings;
    settings.beginGroup(groupOf(layoutKey));
    if (settings.value(kLayoutKey).toString() != layoutKey) {
        return std::nullopt;
    }
    try {
        return columnMappingFromJson(settings.value(kMappingKey).toByteArray(),
                                     QStringLiteral("settings %1").arg(settings.group()));
    } catch (const std::exception&) {
        return std::nullopt; // written by another version: ask again
    }
}

void MappingMemory::remember(const QString& layoutKey, const ColumnMapping& mapping) {
    QSettings settings;
    settings.beginGroup(groupOf(layoutKey));
    settings.setValue(kLayoutKey, layoutKey);
    settings.setValue(kMappingKey, columnMappingToJson(mapping));
}

std::optional<ColumnMapping> MappingMemory::recallFor(const QString& path) {
    try {
        return recall(fileLayoutKey(path));
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

} // namespace vgyro::ui
