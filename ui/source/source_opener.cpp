#include "ui/source/source_opener.hpp"

#include "ui/source/column_mapping_dialog.hpp"
#include "ui/source/file_layout.hpp"
#include "ui/source/remembered_folder.hpp"

#include <QFileDialog>

namespace vgyro::ui {

namespace {

const char* const kDataFileFilter =
    "Recordings (*.csv *.tsv *.txt *.dat *.mat);;CSV/TSV/text (*.csv *.tsv *.txt *.dat);;"
    "MATLAB (*.mat);;All files (*)";
const char* const kSessionFilter = "vgyro session (*.vgyro.json *.json)";

} // namespace

SourceOpener::SourceOpener(QWidget* window)
    : QObject(window)
    , window_(window) {}

void SourceOpener::choose(const QString& path, const std::optional<ColumnMapping>& mapping) {
    lastFile_ = path;
    emit fileChosen(path, mapping);
}

void SourceOpener::openFile(const QString& path) {
    choose(path, MappingMemory::recallFor(path));
}

void SourceOpener::openFileAskingMapping(const QString& path) {
    if (const std::optional<ColumnMapping> remembered = MappingMemory::recallFor(path)) {
        choose(path, remembered);
    } else {
        askColumnMapping(path, std::nullopt);
    }
}

void SourceOpener::editColumnMapping(const std::optional<ColumnMapping>& shownMapping,
                                     const QString& shownPath) {
    if (lastFile_.isEmpty()) {
        emit failed(QStringLiteral("No file"), QStringLiteral("Open a recording first."));
        return;
    }
    // The mapping the file is shown with, else the remembered one, else detection's.
    askColumnMapping(lastFile_, shownPath == lastFile_ && shownMapping
                                    ? shownMapping
                                    : MappingMemory::recallFor(lastFile_));
}

void SourceOpener::askColumnMapping(const QString& path,
                                    const std::optional<ColumnMapping>& initial) {
    try {
        auto* dialog =
            new ColumnMappingDialog(path, initial ? *initial : detectedMapping(path), window_);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this, [this, dialog, path] {
            const ColumnMapping mapping = dialog->mapping();
            try {
                MappingMemory::remember(fileLayoutKey(path), mapping);
            } catch (const std::exception& error) {
                emit message(QString::fromUtf8(error.what()));
            }
            choose(path, mapping);
        });
        lastFile_ = path;
        dialog->open();
    } catch (const std::exception& error) {
        emit failed(QStringLiteral("Cannot read the file"), QString::fromUtf8(error.what()));
    }
}

void SourceOpener::chooseFile() {
    const QString path =
        QFileDialog::getOpenFileName(window_, QStringLiteral("Open a recording"),
                                     openFolder().folder(), QString::fromUtf8(kDataFileFilter));
    if (!path.isEmpty()) {
        openFolder().remember(path);
        openFileAskingMapping(path);
    }
}

void SourceOpener::chooseSessionToOpen() {
    const QString path =
        QFileDialog::getOpenFileName(window_, QStringLiteral("Open a session"),
                                     openFolder().folder(), QString::fromUtf8(kSessionFilter));
    if (!path.isEmpty()) {
        openFolder().remember(path);
        emit sessionChosen(path);
    }
}

QString SourceOpener::chooseSessionToSave() {
    const QString path =
        QFileDialog::getSaveFileName(window_, QStringLiteral("Save the session"),
                                     openFolder().pathFor(QStringLiteral("session.vgyro.json")),
                                     QString::fromUtf8(kSessionFilter));
    if (!path.isEmpty()) {
        openFolder().remember(path);
    }
    return path;
}

} // namespace vgyro::ui
