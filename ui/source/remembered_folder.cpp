#include "ui/source/remembered_folder.hpp"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace vgyro::ui {

RememberedFolder::RememberedFolder(QString settingsKey)
    : key_(std::move(settingsKey)) {}

QString RememberedFolder::folder() const {
    return QSettings().value(key_).toString();
}

QString RememberedFolder::pathFor(const QString& fileName) const {
    const QString remembered = folder();
    return remembered.isEmpty() ? fileName : QDir(remembered).filePath(fileName);
}

void RememberedFolder::remember(const QString& chosenPath) const {
    const QFileInfo chosen(chosenPath);
    QSettings().setValue(key_, chosen.isDir() ? chosen.absoluteFilePath() : chosen.absolutePath());
}

RememberedFolder openFolder() {
    return RememberedFolder(QStringLiteral("lastDirectory"));
}

RememberedFolder exportFolder() {
    return RememberedFolder(QStringLiteral("export/lastDirectory"));
}

} // namespace vgyro::ui
