// The q_omega sweep dialog run on the sample recording: its table's columns are all in view.
#include "ui/main_window.hpp"
#include "ui/views/sweep_dialog.hpp"
#include "ui/views/table_model.hpp"

#include <QHeaderView>
#include <QScreen>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QtTest>

using namespace vgyro::ui;

class SweepDialogTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theDialogShowsEveryColumn() {
        MainWindow window;
        window.show();
        window.openFile(QStringLiteral(VGYRO_SAMPLE_DATA_DIR "/table5-turntable-swing.csv"));
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), 60000);
        SweepDialog dialog(window.lastResult()->request, QStringLiteral("swing"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QSignalSpy finished(&dialog, &SweepDialog::finished);
        dialog.setQOmegaList(QStringLiteral("1e10, 1e4, 1e2"));
        dialog.start();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 120000);
        QVERIFY(finished.front().at(0).toBool());
        QVERIFY(dialog.tableModel()->columnCount() > 5);
        auto* view = dialog.findChild<QTableView*>();
        QCoreApplication::processEvents(); // the layout of the resized dialog
        const int columns = view->horizontalHeader()->length();
        const int screenWidth = dialog.screen()->availableGeometry().width();
        QVERIFY2(dialog.width() <= screenWidth, qPrintable(QString::number(dialog.width())));
        // Every column in view without scrolling sideways, or as wide as the screen allows.
        QVERIFY2(view->viewport()->width() >= columns || dialog.width() == screenWidth,
                 qPrintable(QStringLiteral("viewport %1, columns %2, dialog %3, screen %4")
                                .arg(view->viewport()->width())
                                .arg(columns)
                                .arg(dialog.width())
                                .arg(screenWidth)));
    }
};

QTEST_MAIN(SweepDialogTest)
#include "sweep_dialog_test.moc"
