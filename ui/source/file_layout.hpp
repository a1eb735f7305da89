#pragma once
// What a recording file looks like before it is read: the first lines of a text file (the
// preview and the layout), and the "file layout" key under which a column mapping is
// remembered, so that every file with the same columns is read the same way.

#include "ui/source/column_mapping.hpp"

#include <QString>
#include <optional>
#include <string>

namespace vgyro::ui {

// The start of a text file in whole lines, read without touching the rest of it.
struct FileHead {
    std::string text;
    bool wholeFile = false; // the file ended within the limits
};

inline constexpr int kHeadMaxLines = 200;
inline constexpr qint64 kHeadMaxBytes = 1 << 20;

// Up to maxLines lines or maxBytes bytes (then cut after the last whole line). Throws
// std::runtime_error naming the path when the file cannot be read.
FileHead readFileHead(const QString& path, int maxLines = kHeadMaxLines,
                      qint64 maxBytes = kHeadMaxBytes);

bool isMatFile(const QString& path);

// The layout of a file in words, the same for files with the same columns: for text, the
// detected delimiter and the header's names (or the column count without a header); for
// .mat, each variable's name, class and signal count (the shorter side of a matrix, not
// the recording's length). Throws CsvError or MatError for a file without data.
QString fileLayoutKey(const QString& path);

// The mapping detection gives a file: the reader's delimiter, header and roles for text,
// the reader's variable and orientation detection for .mat. Throws as fileLayoutKey.
ColumnMapping detectedMapping(const QString& path);

// Column mappings kept with QSettings, one group per file layout.
class MappingMemory {
public:
    // nullopt when nothing (or nothing readable) is kept for the layout.
    static std::optional<ColumnMapping> recall(const QString& layoutKey);
    static void remember(const QString& layoutKey, const ColumnMapping& mapping);
    // The mapping kept for the layout of the file at path; nullopt also when the file
    // cannot be read (the load then says why).
    static std::optional<ColumnMapping> recallFor(const QString& path);
};

} // namespace vgyro::ui
