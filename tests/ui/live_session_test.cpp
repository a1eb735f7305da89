// The live settings in the session file: the live panel's fields and the plots' window
// survive a save and reopen (also through the main window), sessions written before live
// mode still load, a bad live field is named in the error, and a live-only session (no
// recording loaded) saves without a source and reopens with its settings.

#include "core/io/csv_writer.hpp"
#include "core/model/recording.hpp"
#include "ui/fusion/live_fusion.hpp"
#include "ui/live/live_source_panel.hpp"
#include "ui/live/replay_live_source.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/session/session.hpp"

#include <QDir>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace vgyro::ui;

namespace {

// Every field away from its default.
LiveSession someLiveSettings() {
    LiveSession live;
    LiveSourcePanel::Fields& f = live.fields;
    f.mode = LiveSourcePanel::Mode::Replay;
    f.serial.portName = QStringLiteral("/dev/pts/7");
    f.serial.baudRateBd = 921600;
    f.serial.dataBits = QSerialPort::Data7;
    f.serial.parity = QSerialPort::EvenParity;
    f.serial.stopBits = QSerialPort::TwoStop;
    f.serial.flowControl = QSerialPort::HardwareControl;
    f.serial.nominalFsHz = 1000.0;
    f.serial.autoReconnect = false; // not the default: turned off is remembered
    f.serial.recordFolder = QStringLiteral("/tmp/runs");
    f.record = true;
    f.frameFormatSpec =
        QStringLiteral("binary:gyros=16,type=int16,order=le,sync=AA55,counter=16,checksum=crc16");
    f.replayFile = QStringLiteral("/tmp/board.bin");
    f.replaySpeed = 2.5;
    live.windowS = 42.5;
    return live;
}

QByteArray withLiveField(const QByteArray& json, const QString& key, const QJsonValue& value) {
    QJsonObject root = QJsonDocument::fromJson(json).object();
    QJsonObject live = root.value(QStringLiteral("live")).toObject();
    live[key] = value;
    root[QStringLiteral("live")] = live;
    return QJsonDocument(root).toJson();
}

} // namespace

class LiveSessionTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void liveSettingsSurviveTheSessionFile() {
        Session session;
        session.live = someLiveSettings();
        const QByteArray json = sessionToJson(session, QStringLiteral("/tmp"));
        const Session back =
            sessionFromJson(json, QStringLiteral("s.json"), QStringLiteral("/tmp"));
        QVERIFY(back.live.has_value());
        QVERIFY(*back.live == someLiveSettings());
        QVERIFY(json.contains("\"parity\": \"even\""));
        QVERIFY(json.contains("\"window_s\": 42.5"));
    }

    void aSessionWithoutLiveSettingsStillLoads() {
        QJsonObject root =
            QJsonDocument::fromJson(sessionToJson(Session{}, QStringLiteral("/tmp"))).object();
        root.remove(QStringLiteral("live"));
        const Session back = sessionFromJson(QJsonDocument(root).toJson(),
                                             QStringLiteral("old.json"), QStringLiteral("/tmp"));
        QVERIFY(!back.live.has_value());
    }

    void aBadLiveFieldIsNamed() {
        Session session;
        session.live = someLiveSettings();
        const QByteArray json = sessionToJson(session, QStringLiteral("/tmp"));
        const std::vector<std::tuple<QString, QJsonValue, QString>> cases = {
            {QStringLiteral("parity"), QStringLiteral("purple"), QStringLiteral("one of \"none\"")},
            {QStringLiteral("window_s"), 0.0, QStringLiteral("from 0.1 to 3600")},
            {QStringLiteral("baud_bd"), 115200.5, QStringLiteral("a whole number of Bd")},
            {QStringLiteral("record"), QStringLiteral("yes"), QStringLiteral("true or false")}};
        for (const auto& [key, value, expected] : cases) {
            try {
                sessionFromJson(withLiveField(json, key, value), QStringLiteral("s.json"),
                                QStringLiteral("/tmp"));
                QFAIL(qPrintable(key + QStringLiteral(" was accepted")));
            } catch (const JsonFieldError& error) {
                const QString message = QString::fromUtf8(error.what());
                QVERIFY2(message.contains(QStringLiteral("s.json: field 'live.") + key + "'"),
                         qPrintable(message));
                QVERIFY2(message.contains(expected), qPrintable(message));
            }
        }
    }

    void theWindowRestoresTheLivePanelAndPlotWindow() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("live.vgyro.json"));
        const LiveSession expected = someLiveSettings();
        {
            MainWindow window;
            window.show();
            window.simulate(QStringLiteral("static"), 1);
            QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), 30000);
            window.livePanel()->setFields(expected.fields);
            window.findChild<QDoubleSpinBox*>(QStringLiteral("liveWindow"))
                ->setValue(expected.windowS);
            window.saveSession(path);
        }
        MainWindow reopened;
        reopened.show();
        reopened.openSession(path);
        QVERIFY(reopened.livePanel()->fields() == expected.fields);
        QCOMPARE(reopened.findChild<QDoubleSpinBox*>(QStringLiteral("liveWindow"))->value(),
                 expected.windowS);
        QTRY_VERIFY_WITH_TIMEOUT(reopened.lastResult() && !reopened.isBusy(), 30000);
    }

    void aLiveOnlySessionSavesAndReopens() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("live-only.vgyro.json"));
        // A 3-gyro stream to give the array model its size, as a replay at full speed.
        const QString board = dir.filePath(QStringLiteral("board.csv"));
        vgyro::Recording recording;
        recording.fsHz = 100.0;
        recording.timeS = Eigen::VectorXd::LinSpaced(200, 0.0, 1.99);
        recording.ratesDps = Eigen::MatrixXd::Constant(3, 200, 1.5);
        vgyro::writeRecordingCsv(board.toStdString(), recording, {});
        const auto replay = [&board] {
            return std::make_shared<ReplayLiveSource>(
                ReplaySettings{board, ReplaySettings::FileKind::Auto, {}, 0.0, 0.0});
        };
        const LiveSession expected = someLiveSettings();
        const std::vector<double> arw{2.5, 3.5, 4.5};
        {
            MainWindow window;
            window.show();
            QVERIFY(!window.source()); // nothing loaded: only live
            const auto source = replay();
            window.startLive(source);
            source->start();
            QTRY_VERIFY_WITH_TIMEOUT(window.liveFusion() && window.liveFusion()->shape(), 10000);
            QTRY_COMPARE_WITH_TIMEOUT(window.arrayPanel()->parameters().arwDegPerSqrtHour.size(),
                                      std::size_t{3}, 5000);
            window.arrayPanel()->setNoise(arw, {10.0, 20.0, 30.0}, std::nullopt);
            window.filterPanel()->setQOmega(321.0);
            window.livePanel()->setFields(expected.fields);
            window.findChild<QDoubleSpinBox*>(QStringLiteral("liveWindow"))
                ->setValue(expected.windowS);
            window.saveSession(path); // used to refuse: "nothing to save: no data loaded"
            window.stopLive();
            source->stop();
        }
        const Session saved = readSessionFile(path);
        QVERIFY(!saved.origin); // no "source" in the file
        QVERIFY(saved.live == expected);
        QCOMPARE(saved.array.arwDegPerSqrtHour, arw);

        MainWindow reopened;
        reopened.show();
        QSignalSpy failed(&reopened, &MainWindow::loadFailed);
        reopened.openSession(path);
        QVERIFY(reopened.livePanel()->fields() == expected.fields);
        QCOMPARE(reopened.findChild<QDoubleSpinBox*>(QStringLiteral("liveWindow"))->value(),
                 expected.windowS);
        QCOMPARE(reopened.filterPanel()->qOmega(), 321.0);
        QVERIFY(!reopened.source());
        // The per-gyro noise waits for the stream: a 3-gyro stream gets the session's.
        const auto source = replay();
        reopened.startLive(source);
        source->start();
        QTRY_VERIFY_WITH_TIMEOUT(reopened.liveFusion() && reopened.liveFusion()->shape(), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(reopened.arrayPanel()->parameters().arwDegPerSqrtHour, arw, 5000);
        QCOMPARE(reopened.arrayPanel()->parameters().rrwDegPerHourPerSqrtHour,
                 (std::vector<double>{10.0, 20.0, 30.0}));
        QCOMPARE(failed.size(), 0);
        reopened.stopLive();
        source->stop();
    }

    // The session fuzzer's seeds (fuzz/corpus/session_json) are sessions the reader takes,
    // so fuzzing starts from real files, not from inputs rejected at the first field; what
    // the fuzzer found (regression-*) is refused with the field named, no longer undefined
    // behaviour (which the sanitizer builds of this test would catch).
    void theFuzzSeedsAreSessionsAndItsFindingsAreErrors() {
        const QDir corpus(QStringLiteral(VGYRO_FUZZ_CORPUS "/session_json"));
        const QStringList files = corpus.entryList({QStringLiteral("*.json")}, QDir::Files);
        int seeds = 0;
        bool sawLiveOnly = false;
        for (const QString& name : files) {
            if (name.startsWith(QStringLiteral("regression-"))) {
                continue;
            }
            ++seeds;
            try {
                const Session session = readSessionFile(corpus.filePath(name));
                sawLiveOnly = sawLiveOnly || (!session.origin && session.live);
            } catch (const JsonFieldError& error) {
                QFAIL(error.what());
            }
        }
        QVERIFY(seeds >= 4);
        QVERIFY(sawLiveOnly);
        // compared_gyro 6666666661: outside int, was converted anyway.
        try {
            readSessionFile(
                corpus.filePath(QStringLiteral("regression-compared-gyro-overflow.json")));
            QFAIL("a compared gyro of 6666666661 was taken");
        } catch (const JsonFieldError& error) {
            QVERIFY2(QString::fromUtf8(error.what()).contains(QStringLiteral("compared_gyro")),
                     error.what());
            QVERIFY2(QString::fromUtf8(error.what()).contains(QStringLiteral("from 0 to 256")),
                     error.what());
        }
    }
};

QTEST_MAIN(LiveSessionTest)
#include "live_session_test.moc"
