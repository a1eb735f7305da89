// The desktop program started as a user starts it: `vgyro --session FILE --screenshot OUT`
// in its own process must render the session's data, as File > Open session does.

#include "ui/main_window.hpp"

#include <QColor>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace vgyro::ui;

namespace {

const QString kSwingFile = QStringLiteral(VGYRO_SAMPLE_DATA_DIR "/table5-turntable-swing.csv");
constexpr int kTimeoutMs = 120000;

// Pixels of a strong colour: curves are drawn in saturated colours, while the empty window
// (frames, text, grey docks, the "no data" text) has almost none.
int saturatedPixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.hsvSaturationF() > 0.5F && c.valueF() > 0.3F) {
                ++count;
            }
        }
    }
    return count;
}

// Runs the GUI program with a fresh settings folder; its exit code (-1 on a timeout).
int runVgyro(const QStringList& arguments, QString& errors) {
    QTemporaryDir config;
    QProcess vgyro;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    // The test's own platform (xcb under scripts/test-xcb), offscreen when none is set.
    if (!environment.contains(QStringLiteral("QT_QPA_PLATFORM"))) {
        environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    }
    environment.insert(QStringLiteral("XDG_CONFIG_HOME"), config.path());
    vgyro.setProcessEnvironment(environment);
    vgyro.start(QStringLiteral(VGYRO_GUI_PATH), arguments);
    if (!vgyro.waitForFinished(kTimeoutMs)) {
        vgyro.kill();
        vgyro.waitForFinished();
        return -1;
    }
    errors = QString::fromUtf8(vgyro.readAllStandardError());
    return vgyro.exitStatus() == QProcess::NormalExit ? vgyro.exitCode() : -1;
}

} // namespace

class GuiStartTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aSessionGivenAtStartShowsItsData() {
        QTemporaryDir dir;
        const QString sessionPath = dir.filePath(QStringLiteral("s.json"));
        {
            MainWindow window;
            window.show();
            window.openFile(kSwingFile);
            QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
            window.saveSession(sessionPath);
        }
        const QString fromSession = dir.filePath(QStringLiteral("session.png"));
        const QString fromFile = dir.filePath(QStringLiteral("file.png"));
        QString errors;
        QCOMPARE(runVgyro({QStringLiteral("--session"), sessionPath, QStringLiteral("--screenshot"),
                           fromSession, QStringLiteral("--size"), QStringLiteral("1280x720")},
                          errors),
                 0);
        QCOMPARE(runVgyro({kSwingFile, QStringLiteral("--screenshot"), fromFile,
                           QStringLiteral("--size"), QStringLiteral("1280x720")},
                          errors),
                 0);
        const QImage session(fromSession);
        const QImage file(fromFile);
        QCOMPARE(session.size(), file.size());
        // The same data in the same window: about as many curve pixels as opening the file
        // (the session may keep another view, hence not exactly as many), and many of them.
        const int sessionCurves = saturatedPixels(session);
        const int fileCurves = saturatedPixels(file);
        QVERIFY2(fileCurves > 5000, qPrintable(QString::number(fileCurves)));
        QVERIFY2(sessionCurves > fileCurves / 2,
                 qPrintable(QStringLiteral("%1 vs %2").arg(sessionCurves).arg(fileCurves)));
    }

    void aBadSessionGivenAtStartFailsWithItsError() {
        QTemporaryDir dir;
        const QString sessionPath = dir.filePath(QStringLiteral("bad.json"));
        QFile bad(sessionPath);
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"version\": 1}");
        bad.close();
        QString errors;
        QCOMPARE(runVgyro({QStringLiteral("--session"), sessionPath, QStringLiteral("--screenshot"),
                           dir.filePath(QStringLiteral("out.png"))},
                          errors),
                 1);
        QVERIFY2(errors.contains(sessionPath), qPrintable(errors));
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("out.png"))));
    }
};

QTEST_MAIN(GuiStartTest)
#include "gui_start_test.moc"
