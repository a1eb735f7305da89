// SerialLiveSource over a real pseudo-terminal pair: every sample arrives in order, an
// unplug is reported in words, the recording holds exactly what arrived, reconnecting finds
// the port again and goes on in a new segment, and open errors say what is wrong.

#include "core/io/csv_reader.hpp"
#include "core/io/segment_marker.hpp"
#include "core/pipeline/live_history.hpp"
#include "core/stream/frame_encoder.hpp"
#include "tests/ui/pty_pair.hpp"
#include "ui/live/serial_live_source.hpp"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <chrono>
#include <thread>
#include <vector>

using vgyro::LiveBlock;
using vgyro::ui::LiveSource;
using vgyro::ui::SerialLiveSource;
using vgyro::ui::SerialSettings;
using State = vgyro::ui::LiveSource::State;

namespace {

constexpr int kGyros = 4;
constexpr double kScaleDps = 0.01;
constexpr double kFsHz = 1000.0;

// The rate of gyro i in sample k: whole multiples of the scale, so the int16 frames carry
// them exactly.
double expectedRateDps(std::uint64_t k, int i) {
    const auto count =
        static_cast<long long>((k * 37U + static_cast<std::uint64_t>(i) * 101U) % 4001U) - 2000;
    return static_cast<double>(count) * kScaleDps;
}

std::vector<std::uint8_t> encodeFrames(const vgyro::FrameFormat& format, std::uint64_t first,
                                       std::uint64_t count) {
    const vgyro::FrameEncoder encoder(format);
    std::vector<std::uint8_t> bytes;
    std::array<double, kGyros> rates{};
    for (std::uint64_t k = first; k < first + count; ++k) {
        for (int i = 0; i < kGyros; ++i) {
            rates[static_cast<std::size_t>(i)] = expectedRateDps(k, i);
        }
        vgyro::StreamSample sample;
        sample.ratesDps = rates;
        sample.counter = k;
        sample.timeS = static_cast<double>(k) / kFsHz;
        encoder.append(sample, bytes);
    }
    return bytes;
}

// Writes bytes in uneven pieces (1..173 bytes) with short pauses, as a UART would deliver
// them, so frames are split across reads at many different boundaries.
void writeInPieces(const vgyro::test::PtyPair& pty, const std::vector<std::uint8_t>& bytes) {
    std::size_t offset = 0;
    std::size_t piece = 1;
    int pieces = 0;
    while (offset < bytes.size()) {
        const std::size_t size = std::min(piece, bytes.size() - offset);
        if (!pty.write(std::span(bytes).subspan(offset, size))) {
            return;
        }
        offset += size;
        piece = piece * 7 % 173 + 1;
        if (++pieces % 16 == 0) {
            std::this_thread::sleep_for(std::chrono::microseconds(300));
        }
    }
}

// Takes blocks until `count` samples have arrived or the timeout passes.
std::vector<LiveBlock> collect(LiveSource& source, std::uint64_t count,
                               std::chrono::seconds timeout = std::chrono::seconds(30)) {
    std::vector<LiveBlock> blocks;
    std::uint64_t received = 0;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (received < count && std::chrono::steady_clock::now() < deadline) {
        QCoreApplication::processEvents();
        for (LiveBlock& block : source.takeBlocks()) {
            received += static_cast<std::uint64_t>(block.sampleCount());
            blocks.push_back(std::move(block));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return blocks;
}

SerialSettings settingsFor(const std::string& portPath, const std::string& spec) {
    SerialSettings settings;
    settings.portName = QString::fromStdString(portPath);
    settings.baudRateBd = 115200;
    settings.frameFormat = vgyro::FrameFormat::parse(spec);
    settings.nominalFsHz = kFsHz;
    return settings;
}

const std::string kBinarySpec =
    "binary:gyros=4,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01";

// Checks that the blocks hold samples first, first+1, ... in order with the expected rates,
// and returns how many there were.
std::uint64_t checkInOrder(const std::vector<LiveBlock>& blocks, std::uint64_t first) {
    std::uint64_t k = first;
    for (const LiveBlock& block : blocks) {
        if (block.gyroCount() != kGyros) {
            QTest::qFail("wrong gyro count", __FILE__, __LINE__);
            return 0;
        }
        for (Eigen::Index j = 0; j < block.sampleCount(); ++j, ++k) {
            if (block.sampleIndex[static_cast<std::size_t>(j)] != k ||
                block.timeS[j] != static_cast<double>(k) / kFsHz) {
                QTest::qFail(qPrintable(QStringLiteral("sample %1 out of order").arg(k)), __FILE__,
                             __LINE__);
                return 0;
            }
            for (int i = 0; i < kGyros; ++i) {
                if (block.ratesDps(i, j) != expectedRateDps(k, i)) {
                    QTest::qFail(
                        qPrintable(QStringLiteral("sample %1 gyro %2 wrong").arg(k).arg(i)),
                        __FILE__, __LINE__);
                    return 0;
                }
            }
        }
    }
    return k - first;
}

// Checks that the blocks hold a segment begun by a reopened port: frames first, first+1, ...
// with their rates, at sample index and time counted from 0 again. Returns how many.
std::uint64_t checkSegment(const std::vector<LiveBlock>& blocks, std::uint64_t firstFrame) {
    std::uint64_t k = 0;
    for (const LiveBlock& block : blocks) {
        for (Eigen::Index j = 0; j < block.sampleCount(); ++j, ++k) {
            bool ok = block.sampleIndex[static_cast<std::size_t>(j)] == k &&
                      block.timeS[j] == static_cast<double>(k) / kFsHz;
            for (int i = 0; i < kGyros; ++i) {
                ok = ok && block.ratesDps(i, j) == expectedRateDps(firstFrame + k, i);
            }
            if (!ok) {
                QTest::qFail(qPrintable(QStringLiteral("segment sample %1 wrong").arg(k)), __FILE__,
                             __LINE__);
                return 0;
            }
        }
    }
    return k;
}

QByteArray readFile(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class SerialLiveSourceTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void streamsEverySampleInOrderRecordsItAndReportsTheUnplug() {
        constexpr std::uint64_t kSamples = 6000;
        vgyro::test::PtyPair pty;
        QTemporaryDir recordDir;
        SerialSettings settings = settingsFor(pty.slavePath(), kBinarySpec);
        settings.recordFolder = recordDir.path();
        settings.autoReconnect = false; // turned off, an unplug ends the stream
        SerialLiveSource source(settings);
        // Received on this thread (queued), so the list is only touched here.
        QObject receiver;
        std::vector<State> states;
        QObject::connect(&source, &LiveSource::stateChanged, &receiver,
                         [&states](State state, const QString&) { states.push_back(state); });
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Running, 5000);

        const std::vector<std::uint8_t> bytes = encodeFrames(settings.frameFormat, 0, kSamples);
        std::thread writer([&] { writeInPieces(pty, bytes); });
        const std::vector<LiveBlock> blocks = collect(source, kSamples);
        writer.join();
        QCOMPARE(checkInOrder(blocks, 0), kSamples);
        // Batches, not one block per frame: at most one block per read, and far fewer
        // than frames.
        QVERIFY(blocks.size() < kSamples / 10);

        // Still connected, the files on disk already hold every sample in whole lines: they
        // are flushed at least once a second.
        const QStringList files = source.recordingFiles();
        QCOMPARE(files.size(), 2);
        const auto csvDataLines = [&files] {
            const QByteArray csv = readFile(files[1]);
            return csv.endsWith('\n') ? csv.count('\n') - csv.count("\n#") - 2 : -1;
        };
        QTRY_COMPARE_WITH_TIMEOUT(csvDataLines(), static_cast<qsizetype>(kSamples), 1000);
        QCOMPARE(readFile(files[0]).size(), static_cast<qsizetype>(bytes.size()));

        pty.closeMaster();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Failed, 5000);
        QVERIFY2(source.stateMessage().contains(QStringLiteral("gone")),
                 qPrintable(source.stateMessage()));
        QVERIFY(source.stateMessage().contains(QString::fromStdString(pty.slavePath())));

        const vgyro::ui::LiveCounters counters = source.counters();
        QCOMPARE(counters.frames, kSamples);
        QCOMPARE(counters.bytes, static_cast<std::uint64_t>(bytes.size()));
        QCOMPARE(counters.badFrames, 0U);
        QCOMPARE(counters.checksumFailures, 0U);
        QCOMPARE(counters.droppedSamples, 0U);

        // The recording is closed after the unplug: raw bytes exactly as written, and a CSV
        // of whole lines that reads back as every received sample.
        QCOMPARE(source.recordingFiles(), files);
        QVERIFY(files[0].endsWith(QStringLiteral(".bin")));
        const QByteArray raw = readFile(files[0]);
        QCOMPARE(raw, QByteArray(reinterpret_cast<const char*>(bytes.data()),
                                 static_cast<qsizetype>(bytes.size())));
        const QByteArray csv = readFile(files[1]);
        QVERIFY(csv.endsWith('\n'));
        QVERIFY(csv.contains(QByteArray("# frame format: ") +
                             QByteArray::fromStdString(settings.frameFormat.spec())));
        QVERIFY(csv.contains("time_s,gyro1_dps,gyro2_dps,gyro3_dps,gyro4_dps\n"));
        const vgyro::CsvReadResult read = vgyro::readCsvFile(files[1].toStdString(), {});
        QCOMPARE(read.recording.sampleCount(), static_cast<Eigen::Index>(kSamples));
        QCOMPARE(read.recording.gyroCount(), kGyros);
        QCOMPARE(read.report.fsHz, kFsHz);
        for (Eigen::Index k = 0; k < read.recording.sampleCount(); ++k) {
            QCOMPARE(read.recording.timeS[k], static_cast<double>(k) / kFsHz);
            for (int i = 0; i < kGyros; ++i) {
                QCOMPARE(read.recording.ratesDps(i, k),
                         expectedRateDps(static_cast<std::uint64_t>(k), i));
            }
        }
        // Connecting, Running, Failed: nothing more.
        QTRY_COMPARE(states.size(), 3U);
        QCOMPARE(states, (std::vector<State>{State::Connecting, State::Running, State::Failed}));
    }

    void asciiLinesOnArrivalTimeGetStrictlyIncreasingTimes() {
        constexpr std::uint64_t kSamples = 2000;
        vgyro::test::PtyPair pty;
        SerialSettings settings = settingsFor(pty.slavePath(), "ascii:gyros=4,sep=comma");
        settings.nominalFsHz = 0.0; // no time field, no rate: arrival time
        SerialLiveSource source(settings);
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Running, 5000);
        const auto started = std::chrono::steady_clock::now();
        std::thread writer(
            [&] { writeInPieces(pty, encodeFrames(settings.frameFormat, 0, kSamples)); });
        const std::vector<LiveBlock> blocks = collect(source, kSamples);
        writer.join();
        const double elapsedS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        double previousS = 0.0;
        std::uint64_t k = 0;
        for (const LiveBlock& block : blocks) {
            for (Eigen::Index j = 0; j < block.sampleCount(); ++j, ++k) {
                QVERIFY(block.timeS[j] > previousS);
                previousS = block.timeS[j];
                QCOMPARE(block.ratesDps(2, j), expectedRateDps(k, 2));
            }
        }
        QCOMPARE(k, kSamples);
        // Seconds since connecting: no later than the moment the test took the last block.
        QVERIFY(previousS <= elapsedS + 5.0);
    }

    void reconnectsWhenThePortComesBackInANewSegment() {
        // The port is a symbolic link; re-pointing it to a new pty is the device coming back
        // under the same name.
        QTemporaryDir dir;
        QTemporaryDir recordDir;
        const QString link = dir.filePath(QStringLiteral("gyro-board"));
        auto first = std::make_unique<vgyro::test::PtyPair>();
        QVERIFY(QFile::link(QString::fromStdString(first->slavePath()), link));
        SerialSettings settings = settingsFor(link.toStdString(), kBinarySpec);
        QVERIFY(settings.autoReconnect); // on by default
        settings.recordFolder = recordDir.path();
        SerialLiveSource source(settings);
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Running, 5000);
        // Frames 0 .. 99 and the first half of frame 100: the cable came loose inside it.
        std::vector<std::uint8_t> bytes = encodeFrames(settings.frameFormat, 0, 101);
        bytes.resize(bytes.size() - vgyro::FrameFormat::parse(kBinarySpec).binaryFrameBytes() / 2);
        QVERIFY(first->write(bytes));
        std::vector<LiveBlock> blocks = collect(source, 100);
        QCOMPARE(checkInOrder(blocks, 0), 100U);

        first->closeMaster();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Reconnecting, 5000);
        // The last sample before the loss is frame 99, at 99 / 1000 Hz.
        const QString lost = QStringLiteral("port lost at 0.099 s: waiting for ") + link + " (";
        QVERIFY2(source.stateMessage().startsWith(lost), qPrintable(source.stateMessage()));

        // The board was "off" for frames 100..199, then sends 200..299.
        vgyro::test::PtyPair second;
        QVERIFY(QFile::remove(link));
        QVERIFY(QFile::link(QString::fromStdString(second.slavePath()), link));
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Running, 5000);
        const QString back = source.stateMessage();
        const QRegularExpressionMatch match =
            QRegularExpression(QStringLiteral("^port back after ([0-9.e+-]+) s: new segment 2; "
                                              "reading ") +
                               QRegularExpression::escape(link) + QStringLiteral(" "))
                .match(back);
        QVERIFY2(match.hasMatch(), qPrintable(back));
        const QString gapText = match.captured(1);
        QVERIFY(gapText.toDouble() > 0.0);
        QVERIFY(second.write(encodeFrames(settings.frameFormat, 200, 100)));
        const std::vector<LiveBlock> after = collect(source, 100);
        // The new segment continues nothing: its sample index and time start again at 0, and
        // the frames the board sent while away count as no dropped samples.
        QVERIFY(!after.empty());
        QCOMPARE(after.front().segmentStarts.size(), 1U);
        const vgyro::LiveSegmentStart& start = after.front().segmentStarts.front();
        QCOMPARE(start.sample, 0);
        QCOMPARE(start.cause, vgyro::SegmentCause::PortReopened);
        QCOMPARE(start.resetAfterS, 0.099);
        QCOMPARE(start.gapS, gapText.toDouble());
        QCOMPARE(checkSegment(after, 200), 100U);
        QCOMPARE(source.activity().segment, 2);
        QCOMPARE(vgyro::ui::segmentNote(source.activity()),
                 QStringLiteral("port back after %1 s: new segment 2").arg(gapText));
        QCOMPARE(source.counters().frames, 200U);
        QCOMPARE(source.counters().droppedSamples, 0U);
        // The half frame was dropped at the unplug: joined to frame 200 it would fail its CRC.
        QCOMPARE(source.counters().checksumFailures, 0U);
        QCOMPARE(source.counters().badFrames, 0U);

        // The live history, fed everything in order, holds the new segment alone.
        blocks.insert(blocks.end(), after.begin(), after.end());
        vgyro::LiveHistory history(1000);
        for (const LiveBlock& block : blocks) {
            history.append(block);
        }
        QCOMPARE(history.segment(), 2);
        QCOMPARE(history.size(), 100);
        QCOMPARE(history.previousSegmentEndS(), 0.099);
        const vgyro::Recording held = history.recording(0, 100, kFsHz);
        for (Eigen::Index k = 0; k < 100; ++k) {
            for (int i = 0; i < kGyros; ++i) {
                QCOMPARE(held.ratesDps(i, k),
                         expectedRateDps(200 + static_cast<std::uint64_t>(k), i));
            }
        }

        const QStringList files = source.recordingFiles();
        source.stop();
        QCOMPARE(source.state(), State::Idle);
        // The CSV: 100 rows, the reopened-port marker, 100 rows.
        QCOMPARE(files.size(), 2);
        const QList<QByteArray> lines = readFile(files[1]).split('\n');
        const qsizetype header =
            lines.indexOf(QByteArray("time_s,gyro1_dps,gyro2_dps,gyro3_dps,gyro4_dps"));
        QVERIFY(header >= 0);
        const QByteArray marker =
            QByteArray::fromStdString(vgyro::reopenedMarkerLine(2, gapText.toDouble())).chopped(1);
        QCOMPARE(lines.indexOf(marker), header + 101);
        QCOMPARE(lines.size(), header + 1 + 100 + 1 + 100 + 1); // the file ends in a newline
        QVERIFY2(marker.contains("gap of " + gapText.toLatin1() + " s"), marker.constData());
        // Read one segment at a time: each run's samples, their time from 0.
        for (const int segment : {1, 2}) {
            vgyro::CsvReadOptions options;
            options.segment = segment;
            const vgyro::CsvReadResult read = vgyro::readCsvFile(files[1].toStdString(), options);
            QCOMPARE(read.report.segmentCount, 2);
            QCOMPARE(read.recording.sampleCount(), 100);
            const std::uint64_t firstFrame = segment == 1 ? 0 : 200;
            for (Eigen::Index k = 0; k < 100; ++k) {
                QCOMPARE(read.recording.timeS[k], static_cast<double>(k) / kFsHz);
                for (int i = 0; i < kGyros; ++i) {
                    QCOMPARE(read.recording.ratesDps(i, k),
                             expectedRateDps(firstFrame + static_cast<std::uint64_t>(k), i));
                }
            }
        }
    }

    void openErrorsAreInPlainWords() {
        SerialSettings settings = settingsFor("/dev/vgyro-no-such-port", kBinarySpec);
        SerialLiveSource missing(settings);
        missing.start();
        QTRY_COMPARE_WITH_TIMEOUT(missing.state(), State::Failed, 5000);
        QVERIFY2(missing.stateMessage().contains(QStringLiteral("does not exist")),
                 qPrintable(missing.stateMessage()));

        vgyro::test::PtyPair pty;
        SerialLiveSource holder(settingsFor(pty.slavePath(), kBinarySpec));
        holder.start();
        QTRY_COMPARE_WITH_TIMEOUT(holder.state(), State::Running, 5000);
        SerialLiveSource second(settingsFor(pty.slavePath(), kBinarySpec));
        second.start();
        QTRY_COMPARE_WITH_TIMEOUT(second.state(), State::Failed, 5000);
        QVERIFY2(second.stateMessage().contains(QStringLiteral("busy")),
                 qPrintable(second.stateMessage()));
    }

    void noPermissionIsNamed() {
        if (::geteuid() == 0) {
            QSKIP("root may open any file");
        }
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("locked-port"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.close();
        QVERIFY(file.setPermissions(QFileDevice::Permissions()));
        SerialLiveSource source(settingsFor(path.toStdString(), kBinarySpec));
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Failed, 5000);
        QVERIFY2(source.stateMessage().contains(QStringLiteral("no permission")),
                 qPrintable(source.stateMessage()));
    }

    void invalidSettingsAreRejectedAtOnce() {
        SerialSettings settings = settingsFor("/dev/ttyUSB0", kBinarySpec);
        settings.portName.clear();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SerialLiveSource{settings});
        settings = settingsFor("/dev/ttyUSB0", kBinarySpec);
        settings.nominalFsHz = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SerialLiveSource{settings});
    }

    void recordingIntoAnUncreatableFolderFailsTheStart() {
        vgyro::test::PtyPair pty;
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("file")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        SerialSettings settings = settingsFor(pty.slavePath(), kBinarySpec);
        settings.recordFolder = dir.filePath(QStringLiteral("file/sub"));
        SerialLiveSource source(settings);
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Failed, 5000);
        QVERIFY2(source.stateMessage().startsWith(QStringLiteral("cannot record")),
                 qPrintable(source.stateMessage()));
    }
};

QTEST_GUILESS_MAIN(SerialLiveSourceTest)
#include "serial_live_source_test.moc"
