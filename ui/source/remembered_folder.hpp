#pragma once
// The folder a file dialog starts in: the one last used for the same purpose (opening data,
// or writing exports), kept in QSettings beside the window settings. Empty until a first
// use: the dialogs then start in the working folder.

#include <QString>

namespace vgyro::ui {

class RememberedFolder {
public:
    explicit RememberedFolder(QString settingsKey);

    QString folder() const;
    // `fileName` in the remembered folder (the file name alone before a first use).
    QString pathFor(const QString& fileName) const;
    // Remembers the folder of a chosen file, or a chosen folder itself.
    void remember(const QString& chosenPath) const;

private:
    QString key_;
};

// The two purposes: where recordings and sessions are opened from, where exports go.
RememberedFolder openFolder();
RememberedFolder exportFolder();

} // namespace vgyro::ui
