#pragma once
// The status bar's word after an export: where the files went, and a button that opens
// their folder in the desktop's file manager. Hidden until the first export.

#include <QString>
#include <QTimer>
#include <QWidget>

class QLabel;
class QToolButton;

namespace vgyro::ui {

class ExportNotice : public QWidget {
    Q_OBJECT
public:
    // How long a notice stays [ms].
    static constexpr int kShownMs = 20000;

    explicit ExportNotice(QWidget* parent = nullptr);

    // message: "plot written to /a/b/plot.png"; folder: the folder to open ("/a/b").
    void showWritten(const QString& message, const QString& folder);
    QString text() const;
    QString folder() const { return folder_; }

public slots:
    // QDesktopServices opens the folder (the file manager of the desktop).
    void openFolder() const;

private:
    QLabel* text_;
    QToolButton* open_;
    QString folder_;
    QTimer hideTimer_;
};

} // namespace vgyro::ui
