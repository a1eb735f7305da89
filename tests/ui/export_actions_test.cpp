// Exports as a user makes them: "current plot" is the plot clicked last (on the Time and the
// Bode tab), the status bar then names the file and opens its folder, and the next export's
// dialog starts in the folder the last one went to (remembered in the settings).
#include "ui/export/export_actions.hpp"
#include "ui/export/export_notice.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/main_window.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/interactive_plot.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/source/remembered_folder.hpp"
#include "ui/views/time_series_view.hpp"

#include <QDesktopServices>
#include <QFile>
#include <QFileDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include <functional>

using vgyro::ui::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;
const vgyro::ui::PlotExportSettings kSmall{120.0, 80.0, 96};

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Shows the window and simulates the preset; true once its filters have run.
bool showFiltered(vgyro::ui::MainWindow& window, const QString& preset, std::uint64_t seed) {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        return false;
    }
    window.simulate(preset, seed);
    return QTest::qWaitFor([&] { return window.lastResult() && !window.isBusy(); }, kTimeoutMs);
}

// A press and release at the middle of the plot's canvas: a click, not a zoom.
void click(QwtPlot& plot) {
    QWidget* canvas = plot.canvas();
    const QPoint middle(canvas->width() / 2, canvas->height() / 2);
    QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, middle);
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, middle);
}

// Answers the modal dialogs that open while `run` runs, one `answer` call per dialog.
void withDialogs(const std::function<void()>& run, const std::function<void(QDialog&)>& answer) {
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&answer] {
        if (auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget())) {
            if (dialog->isVisible() && !dialog->property("answered").toBool()) {
                dialog->setProperty("answered", true);
                answer(*dialog);
            }
        }
    });
    poll.start();
    run();
}

} // namespace

// Receives the URLs QDesktopServices is asked to open.
class UrlCatcher : public QObject {
    Q_OBJECT
public:
    QList<QUrl> opened;
public slots:
    void open(const QUrl& url) { opened << url; }
};

class ExportActionsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void cleanup() { QSettings().clear(); }

    void currentPlotIsTheOneClickedLast() {
        QTemporaryDir dir;
        MainWindow window;
        window.resize(1280, 720);
        QVERIFY(showFiltered(window, QStringLiteral("table5-turntable-swing"), 1));

        // What "current plot" writes, as SVG text.
        const auto exported = [&](const char* name) {
            const QString path = dir.filePath(QString::fromLatin1(name));
            window.exports()->writeCurrentPlot(path, kSmall);
            return readAll(path);
        };
        // Before any click: the fused rates.
        QVERIFY(exported("before-click.svg").contains("Fused rates"));
        click(*window.timeView()->rawPlot());
        const QByteArray raw = exported("raw.svg");
        QVERIFY(raw.contains("Raw gyro channels"));
        QVERIFY(!raw.contains("Fused rates"));
        click(*window.timeView()->errorPlot());
        QVERIFY(exported("errors.svg").contains("Errors against the reference"));

        // The Bode tab: the magnitude, its phase plot once clicked.
        QVERIFY(window.showTab(QStringLiteral("bode")));
        QCoreApplication::processEvents();
        QVERIFY(exported("magnitude.svg").contains("magnitude [dB]"));
        click(*window.bodePlot()->phasePlot());
        const QByteArray phase = exported("phase.svg");
        QVERIFY(phase.contains("phase [deg]"));
        QVERIFY(!phase.contains("magnitude [dB]"));
    }

    void theStatusBarSaysWhereAndOpensTheFolder() {
        QTemporaryDir dir;
        MainWindow window;
        QVERIFY(showFiltered(window, QStringLiteral("table2-constant"), 2));
        vgyro::ui::ExportNotice& notice = *window.exportNotice();
        QVERIFY(!notice.isVisible());

        const QString path = dir.filePath(QStringLiteral("plot.png"));
        window.exports()->writeCurrentPlot(path, kSmall);
        QVERIFY(QFile::exists(path));
        QVERIFY(notice.isVisible());
        QCOMPARE(notice.text(), QStringLiteral("plot written to %1").arg(path));

        UrlCatcher catcher;
        QDesktopServices::setUrlHandler(QStringLiteral("file"), &catcher, "open");
        auto* open = notice.findChild<QToolButton*>(QStringLiteral("openExportFolder"));
        QVERIFY(open != nullptr && open->isVisible());
        QTest::mouseClick(open, Qt::LeftButton);
        QDesktopServices::unsetUrlHandler(QStringLiteral("file"));
        QCOMPARE(catcher.opened, QList<QUrl>{QUrl::fromLocalFile(dir.path())});
    }

    void dialogsStartInTheLastExportFolder() {
        QTemporaryDir dir;
        MainWindow window;
        QVERIFY(showFiltered(window, QStringLiteral("table2-constant"), 2));

        // Export a plot into dir through the dialogs: the file dialog, then the settings.
        const QString path = dir.filePath(QStringLiteral("plot.png"));
        withDialogs([&] { window.exports()->exportCurrentPlot(); },
                    [&](QDialog& dialog) {
                        if (auto* files = qobject_cast<QFileDialog*>(&dialog)) {
                            files->selectFile(path);
                        }
                        dialog.accept();
                    });
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), kTimeoutMs);
        QCOMPARE(vgyro::ui::exportFolder().folder(), dir.path());

        // The next export's dialog opens in dir, with the default file name.
        QString shownFolder;
        QStringList shownFiles;
        withDialogs([&] { window.exports()->exportStatistics(); },
                    [&](QDialog& dialog) {
                        if (auto* files = qobject_cast<QFileDialog*>(&dialog)) {
                            shownFolder = files->directory().absolutePath();
                            shownFiles = files->selectedFiles();
                        }
                        dialog.reject();
                    });
        QCOMPARE(shownFolder, dir.path());
        QCOMPARE(shownFiles, QStringList{dir.filePath(QStringLiteral("statistics.csv"))});
        // Opening data keeps its own folder.
        QVERIFY(vgyro::ui::openFolder().folder() != dir.path());
    }
};

QTEST_MAIN(ExportActionsTest)
#include "export_actions_test.moc"
