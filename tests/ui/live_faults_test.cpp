// Live faults over a real pseudo-terminal, through the live panel as a user connects: a board
// that resets starts a new segment (the blocks say where, the recording marks it, the status
// says so) while a counter wrap goes on unbroken; a stream that stops while the port stays
// open shows "no data for N s", counting up, until data come back; an unplug and replug is
// said while away and after, once.

#include "core/stream/frame_encoder.hpp"
#include "tests/ui/pty_pair.hpp"
#include "ui/live/live_source_panel.hpp"
#include "ui/live/serial_live_source.hpp"

#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

using vgyro::LiveBlock;
using vgyro::ui::LiveSource;
using vgyro::ui::LiveSourcePanel;
using State = vgyro::ui::LiveSource::State;

namespace {

constexpr double kFsHz = 1000.0;
const char* const kSpec = "binary:gyros=3,type=int16,order=le,sync=AA55,counter=16,checksum=crc16";

// Frames with the counter values first .. first + count - 1 (written modulo 2^16); gyro i of
// the frame with counter value c reads c % 1000 + i deg/s (exact in int16).
std::vector<std::uint8_t> frames(std::uint64_t first, std::uint64_t count) {
    const vgyro::FrameEncoder encoder(vgyro::FrameFormat::parse(kSpec));
    std::vector<std::uint8_t> bytes;
    for (std::uint64_t c = first; c < first + count; ++c) {
        const double base = static_cast<double>(c % 65536 % 1000);
        const std::vector<double> rates{base, base + 1, base + 2};
        encoder.append({rates, c, 0.0, 0.0}, bytes);
    }
    return bytes;
}

// The panel's fields as it starts, set to read kSpec frames from port; time = sample
// index / 1000 Hz.
LiveSourcePanel::Fields serialFields(const LiveSourcePanel& panel, const QString& port) {
    LiveSourcePanel::Fields fields = panel.fields();
    fields.mode = LiveSourcePanel::Mode::Serial;
    fields.serial.portName = port;
    fields.serial.nominalFsHz = kFsHz;
    fields.frameFormatSpec = QString::fromLatin1(kSpec);
    return fields;
}

QLabel* statusOf(LiveSourcePanel& panel) {
    return panel.findChild<QLabel*>(QStringLiteral("status"));
}

std::vector<LiveBlock> takeUntil(LiveSource& source, std::vector<LiveBlock>& blocks,
                                 std::uint64_t samples) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    const auto count = [&blocks] {
        std::uint64_t total = 0;
        for (const LiveBlock& block : blocks) {
            total += static_cast<std::uint64_t>(block.sampleCount());
        }
        return total;
    };
    while (count() < samples && std::chrono::steady_clock::now() < deadline) {
        QCoreApplication::processEvents();
        for (LiveBlock& block : source.takeBlocks()) {
            blocks.push_back(std::move(block));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return blocks;
}

QList<QByteArray> lines(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll().split('\n') : QList<QByteArray>();
}

} // namespace

class LiveFaultsTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aBoardResetStartsASegmentAWrapDoesNotAndAStopIsSaid() {
        vgyro::test::PtyPair pty;
        QTemporaryDir recordDir;
        LiveSourcePanel panel;
        LiveSourcePanel::Fields fields =
            serialFields(panel, QString::fromStdString(pty.slavePath()));
        fields.serial.recordFolder = recordDir.path();
        fields.record = true;
        panel.setFields(fields);
        panel.connectSource();
        const std::shared_ptr<LiveSource> source = panel.source();
        QVERIFY2(source, qPrintable(statusOf(panel)->text()));
        QTRY_COMPARE_WITH_TIMEOUT(source->state(), State::Running, 5000);

        // Segment 1: counters 65036 .. 66035, so the 16-bit counter wraps after 500 frames
        // (65535 -> 0) and goes on to 499. Then the board resets: 0 .. 299 again.
        constexpr std::uint64_t kFirst = 1000;
        constexpr std::uint64_t kSecond = 300;
        QVERIFY(pty.write(frames(65036, kFirst)));
        std::vector<LiveBlock> blocks;
        takeUntil(*source, blocks, kFirst);
        QVERIFY(pty.write(frames(0, kSecond)));
        takeUntil(*source, blocks, kFirst + kSecond);

        // One segment start, at the 1001st sample; the wrap 65535 -> 0 is not one.
        std::vector<std::uint64_t> indices;
        std::vector<double> gyro1;
        std::vector<std::uint64_t> startsAt;
        double resetAfterS = 0.0;
        for (const LiveBlock& block : blocks) {
            for (const vgyro::LiveSegmentStart& start : block.segmentStarts) {
                startsAt.push_back(indices.size() + static_cast<std::uint64_t>(start.sample));
                resetAfterS = start.resetAfterS;
            }
            for (Eigen::Index k = 0; k < block.sampleCount(); ++k) {
                indices.push_back(block.sampleIndex[static_cast<std::size_t>(k)]);
                gyro1.push_back(block.ratesDps(0, k));
            }
        }
        QCOMPARE(indices.size(), kFirst + kSecond);
        QCOMPARE(startsAt, std::vector<std::uint64_t>{kFirst});
        QCOMPARE(indices[kFirst - 1], kFirst - 1); // 0 .. 999 across the wrap, no gap
        QCOMPARE(indices[kFirst], 0U);             // the new segment starts again
        QCOMPARE(gyro1[500], 0.0);                 // counter 0 after the wrap: 0 % 1000
        QCOMPARE(resetAfterS, (kFirst - 1) / kFsHz);
        const vgyro::ui::LiveCounters counters = source->counters();
        QCOMPARE(counters.frames, kFirst + kSecond);
        QCOMPARE(counters.droppedSamples, 0U);
        QCOMPARE(source->activity().segment, 2);
        QTRY_VERIFY_WITH_TIMEOUT(statusOf(panel)->text().contains(
                                     QStringLiteral("board reset at 0.999 s: new segment 2")),
                                 2000);

        // The stream stops, the port stays open: "no data for 2 s", then 3 s.
        QTRY_VERIFY_WITH_TIMEOUT(
            statusOf(panel)->text().contains(QStringLiteral("no data for 2 s")), 4000);
        QTRY_VERIFY_WITH_TIMEOUT(
            statusOf(panel)->text().contains(QStringLiteral("no data for 3 s")), 2000);
        QCOMPARE(source->state(), State::Running);
        // Data again: the note goes within a refresh of the counters (250 ms).
        QVERIFY(pty.write(frames(kSecond, 10)));
        QTRY_VERIFY_WITH_TIMEOUT(!statusOf(panel)->text().contains(QStringLiteral("no data")),
                                 2000);
        QTRY_COMPARE_WITH_TIMEOUT(source->counters().frames, kFirst + kSecond + 10, 2000);

        // The recording: the marker line stands between the 1000th and the 1001st sample.
        const QStringList files =
            std::dynamic_pointer_cast<vgyro::ui::SerialLiveSource>(source)->recordingFiles();
        panel.disconnectSource();
        QCOMPARE(files.size(), 2);
        const QList<QByteArray> csv = lines(files[1]);
        qsizetype dataLines = 0;
        qsizetype markerAfter = -1;
        for (const QByteArray& line : csv) {
            if (line.startsWith("# segment")) {
                QCOMPARE(markerAfter, -1); // once
                markerAfter = dataLines;
                QCOMPARE(line, QByteArray("# segment 2: board reset after time_s=0.999 s, the "
                                          "samples below start again"));
            } else if (!line.isEmpty() && !line.startsWith('#') && !line.startsWith("time_s")) {
                ++dataLines;
            }
        }
        QCOMPARE(markerAfter, static_cast<qsizetype>(kFirst));
        QCOMPARE(dataLines, static_cast<qsizetype>(kFirst + kSecond + 10));
    }

    void anUnplugAndReplugIsSaidInThePanelOnce() {
        // The port is a symbolic link re-pointed to a new pty: the device back under its name.
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("gyro-board"));
        auto first = std::make_unique<vgyro::test::PtyPair>();
        QVERIFY(QFile::link(QString::fromStdString(first->slavePath()), link));
        LiveSourcePanel panel;
        const LiveSourcePanel::Fields fields = serialFields(panel, link);
        QVERIFY(fields.serial.autoReconnect); // on as the panel starts
        panel.setFields(fields);
        panel.connectSource();
        const std::shared_ptr<LiveSource> source = panel.source();
        QVERIFY2(source, qPrintable(statusOf(panel)->text()));
        QTRY_COMPARE_WITH_TIMEOUT(source->state(), State::Running, 5000);
        std::vector<LiveBlock> blocks;
        QVERIFY(first->write(frames(0, 50)));
        takeUntil(*source, blocks, 50);

        first->closeMaster();
        // Frame 49 came last, at 49 / 1000 Hz.
        const QString lost = QStringLiteral("port lost at 0.049 s: waiting for ") + link;
        QTRY_VERIFY2_WITH_TIMEOUT(statusOf(panel)->text().contains(lost),
                                  qPrintable(statusOf(panel)->text()), 5000);

        vgyro::test::PtyPair second;
        QVERIFY(QFile::remove(link));
        QVERIFY(QFile::link(QString::fromStdString(second.slavePath()), link));
        QTRY_COMPARE_WITH_TIMEOUT(source->state(), State::Running, 5000);
        QVERIFY(second.write(frames(0, 50)));
        takeUntil(*source, blocks, 100);
        QCOMPARE(source->activity().segment, 2);
        // Said in the state line, not again under it once the new segment's samples came.
        const QString back = vgyro::ui::segmentNote(source->activity());
        QVERIFY2(back.startsWith(QStringLiteral("port back after ")) &&
                     back.endsWith(QStringLiteral(" s: new segment 2")),
                 qPrintable(back));
        QTRY_VERIFY2_WITH_TIMEOUT(statusOf(panel)->text().contains(back),
                                  qPrintable(statusOf(panel)->text()), 2000);
        QCOMPARE(statusOf(panel)->text().count(QStringLiteral("new segment")), 1);
        panel.disconnectSource();
    }
};

QTEST_MAIN(LiveFaultsTest)
#include "live_faults_test.moc"
