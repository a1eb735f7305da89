#pragma once
// How a recording or a session file is chosen: the file dialogs (starting in the folder used
// last) and, for a recording whose layout vgyro has not seen, the column-mapping dialog first.
// What is chosen goes out as a signal; loading it is the offline controller's job.

#include "ui/source/column_mapping.hpp"

#include <QObject>
#include <QString>
#include <optional>

class QWidget;

namespace vgyro::ui {

class SourceOpener : public QObject {
    Q_OBJECT
public:
    explicit SourceOpener(QWidget* window);

    // The file with the mapping remembered for its layout (none: the readers detect it).
    void openFile(const QString& path);
    // openFile when a mapping is remembered for the file's layout, else the column-mapping
    // dialog, filled in by detection, asks first.
    void openFileAskingMapping(const QString& path);
    // The column-mapping dialog for the last file opened, then that file again.
    void editColumnMapping(const std::optional<ColumnMapping>& shownMapping,
                           const QString& shownPath);
    void chooseFile();
    void chooseSessionToOpen();
    // The path to save a session to, empty when the user cancelled.
    QString chooseSessionToSave();

signals:
    void fileChosen(const QString& path, const std::optional<ColumnMapping>& mapping);
    void sessionChosen(const QString& path);
    void failed(const QString& title, const QString& text);
    void message(const QString& text);

private:
    void askColumnMapping(const QString& path, const std::optional<ColumnMapping>& initial);
    void choose(const QString& path, const std::optional<ColumnMapping>& mapping);

    QWidget* window_;
    QString lastFile_; // the last file opened or tried, for File > Column mapping
};

} // namespace vgyro::ui
