#include "ui/source/recent_files.hpp"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStringList>

namespace vgyro::ui {

namespace {
const QString kRecentFilesKey = QStringLiteral("recentFiles");
} // namespace

RecentFiles::RecentFiles(QMenu* menu, QObject* parent)
    : QObject(parent)
    , menu_(menu) {
    updateMenu();
}

void RecentFiles::add(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kRecentFilesKey).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxFiles) {
        files.removeLast();
    }
    settings.setValue(kRecentFilesKey, files);
    updateMenu();
}

void RecentFiles::updateMenu() {
    menu_->clear();
    const QStringList files = QSettings().value(kRecentFilesKey).toStringList();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        menu_
            ->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()), this,
                        [this, path] { emit chosen(path); })
            ->setToolTip(path);
    }
    menu_->setEnabled(!files.isEmpty());
}

} // namespace vgyro::ui
