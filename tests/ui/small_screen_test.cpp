// The main window on laptop screens: a first start opens within the screen at 1024 x 640 or
// more, and at 1280 x 720 (and at 1024 x 640) every label and button in the docks and the
// source toolbar shows its whole text: no widget narrower than it asks to be, none cut off.
#include "ui/main_window.hpp"
#include "ui/window/window_settings.hpp"

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QToolBar>
#include <QtTest>

using vgyro::ui::firstStartSize;
using vgyro::ui::MainWindow;

namespace {

constexpr int kTimeoutMs = 60000;

// The width a widget needs to show its text: a button's size hint, a label's minimum one
// (a word-wrapped label may be narrower than its one-line text).
int neededWidth(const QWidget& widget) {
    if (qobject_cast<const QAbstractButton*>(&widget) != nullptr) {
        return widget.sizeHint().width();
    }
    return widget.minimumSizeHint().width();
}

// Every visible label or button below `root` that is narrower than it needs, or that sticks
// out of `clip` (the dock's scroll viewport) on the right.
QStringList cutOff(QWidget& root, const QWidget* clip) {
    QStringList found;
    QList<QWidget*> widgets = root.findChildren<QWidget*>();
    for (QWidget* widget : widgets) {
        const bool text = qobject_cast<QLabel*>(widget) != nullptr ||
                          qobject_cast<QAbstractButton*>(widget) != nullptr;
        if (!text || !widget->isVisible() || widget->width() == 0) {
            continue;
        }
        const QString name =
            widget->metaObject()->className() + QStringLiteral(" '") +
            (qobject_cast<QLabel*>(widget) ? qobject_cast<QLabel*>(widget)->text()
                                           : qobject_cast<QAbstractButton*>(widget)->text()) +
            QStringLiteral("'");
        if (widget->width() < neededWidth(*widget)) {
            found << QStringLiteral("%1: %2 px wide, needs %3")
                         .arg(name)
                         .arg(widget->width())
                         .arg(neededWidth(*widget));
        }
        if (clip != nullptr) {
            const int right = widget->mapTo(clip, QPoint(widget->width(), 0)).x();
            if (right > clip->width()) {
                found << QStringLiteral("%1: ends at %2, the dock shows %3 px")
                             .arg(name)
                             .arg(right)
                             .arg(clip->width());
            }
        }
    }
    return found;
}

// cutOff over every dock (each tab of a tabbed pair in turn) and the toolbars.
QStringList cutOffInWindow(MainWindow& window) {
    QStringList found;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        dock->show();
        dock->raise();
        QCoreApplication::processEvents();
        // The panel inside the dock's scroll area (the title bar's buttons have no text).
        auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
        if (scroll == nullptr) {
            found << dock->windowTitle() + QStringLiteral(": not in a scroll area");
            continue;
        }
        const QStringList here = cutOff(*scroll->widget(), scroll->viewport());
        for (const QString& problem : here) {
            found << dock->windowTitle() + QStringLiteral(": ") + problem;
        }
    }
    for (QToolBar* bar : window.findChildren<QToolBar*>()) {
        for (const QString& problem : cutOff(*bar, nullptr)) {
            found << bar->windowTitle() + QStringLiteral(": ") + problem;
        }
        // Nothing pushed into the overflow menu either.
        for (QAction* action : bar->actions()) {
            const QWidget* shown = bar->widgetForAction(action);
            if (!action->isSeparator() && (shown == nullptr || !shown->isVisible())) {
                found << bar->windowTitle() +
                             QStringLiteral(": '%1' not on the bar").arg(action->text());
            }
        }
    }
    return found;
}

} // namespace

class SmallScreenTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aFirstStartOpensAtLeast1024x640WithinTheScreen() {
        // 85 % of the available area, at least 1024 x 640, at most 1600 x 1000, within it.
        QCOMPARE(firstStartSize(QSize(1280, 720)), QSize(1088, 640));
        QCOMPARE(firstStartSize(QSize(1920, 1080)), QSize(1600, 918));
        QCOMPARE(firstStartSize(QSize(3840, 2160)), QSize(1600, 1000));
        QCOMPARE(firstStartSize(QSize(800, 600)), QSize(800, 600));
        QSettings().clear(); // no stored geometry: a first start
        MainWindow window;
        QVERIFY(window.screen() != nullptr);
        QCOMPARE(window.size(), firstStartSize(window.screen()->availableGeometry().size()));
    }

    void theWindowFitsALaptop() {
        MainWindow window;
        const QSize minimum = window.minimumSizeHint();
        QVERIFY2(
            minimum.width() <= 1024 && minimum.height() <= 640,
            qPrintable(
                QStringLiteral("minimum size %1 x %2").arg(minimum.width()).arg(minimum.height())));
        window.resize(1024, 640);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.size(), QSize(1024, 640));
    }

    void everyTextInTheDocksIsReadable_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1280x720") << QSize(1280, 720);
        QTest::newRow("1024x640") << QSize(1024, 640);
    }

    void everyTextInTheDocksIsReadable() {
        QFETCH(QSize, size);
        MainWindow window;
        window.resize(size);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // With data: the panels' labels then hold their longest texts (array shape, bandwidth).
        window.simulate(QStringLiteral("table5-turntable-swing"), 1);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.size(), size);
        const QStringList problems = cutOffInWindow(window);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
    }
};

QTEST_MAIN(SmallScreenTest)
#include "small_screen_test.moc"
