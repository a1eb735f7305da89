// The desktop application on a real X server: the xcb platform under a window manager, the
// user's keys sent through X by xdotool. The offscreen platform of the other UI tests takes
// shortcuts here (it hid the `--session` bug): no window manager that answers a resize with
// the window's size hints, no input focus moving to a new dialog, no real key events.
// Not a ctest entry: it needs $DISPLAY, a window manager and xdotool; scripts/test-xcb starts
// Xvfb and the window manager and runs it.

#include "ui/export/export_settings_dialog.hpp"
#include "ui/main_window.hpp"
#include "ui/source/column_mapping_dialog.hpp"

#include <QAbstractButton>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>
#include <functional>

using namespace vgyro::ui;

namespace {

const QString kSwingFile = QStringLiteral(VGYRO_SAMPLE_DATA_DIR "/table5-turntable-swing.csv");
constexpr int kTimeoutMs = 60000;

// Runs xdotool; false (with its error in the test log) when it fails.
bool xdotool(const QStringList& arguments) {
    QProcess process;
    process.start(QStringLiteral("xdotool"), arguments);
    if (!process.waitForFinished(10000) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
        qWarning("xdotool %s failed: %s", qPrintable(arguments.join(QLatin1Char(' '))),
                 process.readAllStandardError().constData());
        return false;
    }
    return true;
}

// Keys pressed by the user into the window that has the X input focus.
bool pressKeys(const QString& keys) {
    return xdotool({QStringLiteral("key"), QStringLiteral("--clearmodifiers"), keys});
}

bool typeAndPressReturn(const QString& text) {
    return xdotool(
               {QStringLiteral("type"), QStringLiteral("--delay"), QStringLiteral("5"), text}) &&
           pressKeys(QStringLiteral("Return"));
}

// Calls act once a modal dialog of type Dialog is shown and has the input focus. A dialog runs
// its own event loop, so the test cannot wait for it in line: a timer polls from inside that
// loop. Gives up after kTimeoutMs (the test then fails on what the dialog should have done), or
// when owner (the test's window) goes, so it cannot act on a later test's dialog.
template <class Dialog>
void whenDialogIsActive(QObject& owner, const std::function<void(Dialog&)>& act) {
    auto* poll = new QTimer(&owner);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    QObject::connect(poll, &QTimer::timeout, poll, [poll, clock, act] {
        auto* dialog = qobject_cast<Dialog*>(QApplication::activeModalWidget());
        if (dialog != nullptr && dialog->isActiveWindow()) {
            poll->stop();
            poll->deleteLater();
            act(*dialog);
        } else if (clock->elapsed() > kTimeoutMs) {
            poll->stop();
            poll->deleteLater();
        }
    });
    poll->start(50);
}

void waitForPicture(MainWindow& window) {
    QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
}

// The text a button or label shows; empty for other widgets.
QString shownText(const QWidget& widget) {
    if (const auto* button = qobject_cast<const QAbstractButton*>(&widget)) {
        return button->text();
    }
    if (const auto* label = qobject_cast<const QLabel*>(&widget)) {
        return label->text();
    }
    return {};
}

// The part of widget inside all its ancestors up to top (in top's coordinates): what a scroll
// area's viewport or a narrow dock leaves of it.
QRect shownPart(const QWidget& widget, const QWidget& top) {
    QRect part = widget.rect();
    for (const QWidget* w = &widget; w != &top && w->parentWidget() != nullptr;
         w = w->parentWidget()) {
        part = part.translated(w->pos()).intersected(w->parentWidget()->rect());
    }
    return part;
}

QString windowId(const QWidget& window) {
    return QString::number(window.winId());
}

} // namespace

class DesktopXcbTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("xcb"));
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear(); // no remembered column mapping, export size or window geometry
    }

    void aRecordingOpensThroughTheFileDialog() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        whenDialogIsActive<QFileDialog>(window,
                                        [](QFileDialog&) { typeAndPressReturn(kSwingFile); });
        // A file without a remembered layout asks for its column mapping; the detected one
        // is right for this file, so the user accepts it.
        whenDialogIsActive<ColumnMappingDialog>(
            window, [](ColumnMappingDialog&) { pressKeys(QStringLiteral("Return")); });
        QVERIFY(pressKeys(QStringLiteral("ctrl+o")));
        QTRY_VERIFY_WITH_TIMEOUT(window.source().has_value(), kTimeoutMs);
        waitForPicture(window);
        QCOMPARE(QFileInfo(window.source()->origin.filePath).canonicalFilePath(),
                 QFileInfo(kSwingFile).canonicalFilePath());
        // The preset the file was simulated from: 6 gyros at 200 Hz for 60 s.
        QCOMPARE(window.source()->recording->gyroCount(), 6);
        QCOMPARE(window.source()->recording->sampleCount(), 12000);
        QVERIFY2(window.windowTitle().contains(QStringLiteral("table5-turntable-swing.csv")),
                 qPrintable(window.windowTitle()));
    }

    void theWindowManagerResizesTheWindowTo1024x640() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.openFile(kSwingFile);
        waitForPicture(window);
        // Through the window manager, which holds the window to its minimum size. (No --sync:
        // xdotool would wait 10 s for a size the window manager refuses.)
        QVERIFY(xdotool({QStringLiteral("windowsize"), windowId(window), QStringLiteral("1024"),
                         QStringLiteral("640")}));
        QTRY_COMPARE_WITH_TIMEOUT(window.size(), QSize(1024, 640), 5000);
        // At that size every button and label in the docks that is on the screen shows its
        // whole text: the part of it inside the docks' scroll areas is at least as wide as its
        // minimum size hint.
        int checked = 0;
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
            for (QWidget* widget : dock->findChildren<QWidget*>()) {
                const QString text = shownText(*widget);
                const QRect shown = shownPart(*widget, *dock);
                if (text.isEmpty() || !widget->isVisible() || shown.isEmpty()) {
                    continue;
                }
                ++checked;
                QVERIFY2(shown.width() >= widget->minimumSizeHint().width(),
                         qPrintable(QStringLiteral("'%1' in %2: %3 px shown, needs %4")
                                        .arg(text, dock->windowTitle())
                                        .arg(shown.width())
                                        .arg(widget->minimumSizeHint().width())));
            }
        }
        QVERIFY2(checked > 10,
                 qPrintable(QStringLiteral("only %1 buttons and labels with text").arg(checked)));
    }

    void theCurrentPlotExportsThroughTheDialogs() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("fused.png"));
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        window.openFile(kSwingFile);
        waitForPicture(window);
        whenDialogIsActive<QFileDialog>(window, [path](QFileDialog&) { typeAndPressReturn(path); });
        // The size dialog's defaults: 160 mm x 100 mm at 150 dpi.
        whenDialogIsActive<ExportSettingsDialog>(
            window, [](ExportSettingsDialog&) { pressKeys(QStringLiteral("Return")); });
        QVERIFY(pressKeys(QStringLiteral("ctrl+e")));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(path), kTimeoutMs);
        QImage image;
        QVERIFY(image.load(path, "PNG"));
        // 160 mm / 25.4 mm/in * 150 dpi = 944.9 px, 100 mm / 25.4 mm/in * 150 dpi = 590.6 px.
        QCOMPARE(image.size(), QSize(945, 591));
    }
};

QTEST_MAIN(DesktopXcbTest)
#include "desktop_xcb_test.moc"
