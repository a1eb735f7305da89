// ReplayLiveSource: a recording (CSV, .mat) or a raw byte capture replayed through the live
// pipeline delivers exactly its samples, in order, paced by their time stamps.

#include "core/io/csv_writer.hpp"
#include "core/io/mat_file.hpp"
#include "core/stream/frame_encoder.hpp"
#include "ui/live/replay_live_source.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <cmath>
#include <thread>

using vgyro::LiveBlock;
using vgyro::ui::LiveSource;
using vgyro::ui::ReplayLiveSource;
using vgyro::ui::ReplaySettings;
using State = vgyro::ui::LiveSource::State;

namespace {

// A recording whose every value is different: rate of gyro i at sample k = i + k / 1000 and
// a reference of -k / 1000, at fsHz.
vgyro::Recording makeRecording(int gyros, Eigen::Index samples, double fsHz) {
    vgyro::Recording recording;
    recording.fsHz = fsHz;
    recording.timeS = vgyro::Recording::uniformTimeS(samples, fsHz);
    recording.ratesDps.resize(gyros, samples);
    Eigen::VectorXd reference(samples);
    for (Eigen::Index k = 0; k < samples; ++k) {
        for (int i = 0; i < gyros; ++i) {
            recording.ratesDps(i, k) = static_cast<double>(i) + static_cast<double>(k) / 1000.0;
        }
        reference[k] = -static_cast<double>(k) / 1000.0;
    }
    recording.referenceDps = reference;
    recording.channelNames = vgyro::Recording::defaultChannelNames(gyros);
    return recording;
}

// Takes blocks until the source has finished (or failed) and the queue is empty.
std::vector<LiveBlock> collectToEnd(LiveSource& source) {
    std::vector<LiveBlock> blocks;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        QCoreApplication::processEvents();
        const bool ended = source.state() == State::Finished || source.state() == State::Failed;
        for (LiveBlock& block : source.takeBlocks()) {
            blocks.push_back(std::move(block));
        }
        if (ended) {
            break; // taken after the end: nothing more can come
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return blocks;
}

// The blocks, joined, must equal the recording sample for sample.
void compareWithRecording(const std::vector<LiveBlock>& blocks, const vgyro::Recording& expected) {
    Eigen::Index k = 0;
    for (const LiveBlock& block : blocks) {
        QCOMPARE(block.gyroCount(), expected.gyroCount());
        QCOMPARE(block.referenceDps.has_value(), expected.referenceDps.has_value());
        for (Eigen::Index j = 0; j < block.sampleCount(); ++j, ++k) {
            QVERIFY(k < expected.sampleCount());
            QCOMPARE(block.timeS[j], expected.timeS[k]);
            QCOMPARE(block.sampleIndex[static_cast<std::size_t>(j)], static_cast<std::uint64_t>(k));
            for (int i = 0; i < expected.gyroCount(); ++i) {
                QCOMPARE(block.ratesDps(i, j), expected.ratesDps(i, k));
            }
            if (expected.referenceDps) {
                QCOMPARE((*block.referenceDps)[j], (*expected.referenceDps)[k]);
            }
        }
    }
    QCOMPARE(k, expected.sampleCount());
}

// Writes a raw capture to a new file `name` in dir; its path, empty when it cannot be written.
QString writeCapture(const QTemporaryDir& dir, const QString& name,
                     const std::vector<std::uint8_t>& bytes) {
    const QString path = dir.filePath(name);
    QFile file(path);
    const auto size = static_cast<qint64>(bytes.size());
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(reinterpret_cast<const char*>(bytes.data()), size) != size) {
        return {};
    }
    return path;
}

} // namespace

class ReplayLiveSourceTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void csvRecordingAtFullSpeedDeliversExactlyItsSamples() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("run.csv"));
        const vgyro::Recording recording = makeRecording(3, 50000, 1000.0);
        vgyro::writeRecordingCsv(path.toStdString(), recording, {});
        ReplaySettings settings;
        settings.filePath = path;
        settings.speed = 0.0;
        ReplayLiveSource source(settings);
        QCOMPARE(source.resolvedKind(), ReplaySettings::FileKind::Recording);
        QObject receiver; // signals queued to this thread
        int ready = 0;
        QObject::connect(&source, &LiveSource::blocksReady, &receiver, [&ready] { ++ready; });
        source.start();
        const std::vector<LiveBlock> blocks = collectToEnd(source);
        QCOMPARE(source.state(), State::Finished);
        QVERIFY2(source.stateMessage().contains(QStringLiteral("50000 samples")),
                 qPrintable(source.stateMessage()));
        compareWithRecording(blocks, recording);
        QCOMPARE(source.counters().frames, 50000U);
        for (const LiveBlock& block : blocks) {
            QVERIFY(block.sampleCount() <= ReplayLiveSource::kMaxBlockSamples);
        }
        // blocksReady is emitted only when the queue becomes non-empty: never more often
        // than the blocks taken.
        QCoreApplication::processEvents();
        QVERIFY(ready >= 1);
        QVERIFY(static_cast<std::size_t>(ready) <= blocks.size());
    }

    void matRecordingReplaysToo() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("run.mat"));
        const vgyro::Recording recording = makeRecording(2, 3000, 200.0);
        vgyro::writeMatFile(path.toStdString(), recording);
        ReplaySettings settings;
        settings.filePath = path;
        settings.speed = 0.0;
        ReplayLiveSource source(settings);
        source.start();
        compareWithRecording(collectToEnd(source), recording);
        QCOMPARE(source.state(), State::Finished);
    }

    void rawCaptureGoesThroughTheFrameParser() {
        // Frames of 3 gyros and a reference with a sample counter; the bytes between the
        // frames hold garbage and one frame has a broken checksum.
        const auto format = vgyro::FrameFormat::parse(
            "binary:gyros=3,type=float32,order=be,sync=A55A,counter=8,reference,checksum=sum8");
        const vgyro::FrameEncoder encoder(format);
        constexpr double kFsHz = 500.0;
        const vgyro::Recording expected = makeRecording(3, 1000, kFsHz);
        std::vector<std::uint8_t> bytes = {0x01, 0x02, 0xA5}; // garbage before the first frame
        std::vector<double> rates(3);
        for (Eigen::Index k = 0; k < expected.sampleCount(); ++k) {
            for (int i = 0; i < 3; ++i) {
                // float32 frames: the replayed values are the recording's rounded to float.
                rates[static_cast<std::size_t>(i)] =
                    static_cast<double>(static_cast<float>(expected.ratesDps(i, k)));
            }
            vgyro::StreamSample sample;
            sample.ratesDps = rates;
            sample.counter = static_cast<std::uint64_t>(k);
            sample.referenceDps =
                static_cast<double>(static_cast<float>((*expected.referenceDps)[k]));
            encoder.append(sample, bytes);
        }
        QTemporaryDir dir;
        const QString path = writeCapture(dir, QStringLiteral("capture.bin"), bytes);
        QVERIFY(!path.isEmpty());

        ReplaySettings settings;
        settings.filePath = path;
        settings.frameFormat = format;
        settings.nominalFsHz = kFsHz;
        settings.speed = 0.0;
        ReplayLiveSource source(settings);
        QCOMPARE(source.resolvedKind(), ReplaySettings::FileKind::RawCapture);
        source.start();
        const std::vector<LiveBlock> blocks = collectToEnd(source);
        QCOMPARE(source.state(), State::Finished);
        Eigen::Index k = 0;
        for (const LiveBlock& block : blocks) {
            for (Eigen::Index j = 0; j < block.sampleCount(); ++j, ++k) {
                QCOMPARE(block.timeS[j], static_cast<double>(k) / kFsHz);
                QCOMPARE(block.ratesDps(1, j),
                         static_cast<double>(static_cast<float>(expected.ratesDps(1, k))));
                QCOMPARE((*block.referenceDps)[j],
                         static_cast<double>(static_cast<float>((*expected.referenceDps)[k])));
            }
        }
        QCOMPARE(k, expected.sampleCount());
        QCOMPARE(source.counters().bytes, static_cast<std::uint64_t>(bytes.size()));
        QCOMPARE(source.counters().frames, 1000U);
    }

    void pacedReplayTakesTheRecordedTimeOverSpeed() {
        // 1 s of data at 4x: about 0.25 s; at most the first sample is there at once.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("second.csv"));
        const vgyro::Recording recording = makeRecording(2, 1000, 1000.0);
        vgyro::writeRecordingCsv(path.toStdString(), recording, {});
        ReplaySettings settings;
        settings.filePath = path;
        settings.speed = 4.0;
        ReplayLiveSource source(settings);
        const auto started = std::chrono::steady_clock::now();
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(source.state() == State::Running, 5000);
        const std::vector<LiveBlock> blocks = collectToEnd(source);
        const double elapsedS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        compareWithRecording(blocks, recording);
        // The last sample is at 0.999 s of recorded time: 0.24975 s at 4x.
        QVERIFY2(elapsedS >= 0.999 / 4.0, qPrintable(QString::number(elapsedS)));
        QVERIFY2(elapsedS < 2.0, qPrintable(QString::number(elapsedS)));
        // Released tick by tick, not all at once.
        QVERIFY(blocks.size() >= 10);
    }

    void framesCountTheSamplesPlayed() {
        // 10 s at 1x: the frame counter follows the samples handed on, it does not jump to
        // the file's 10000 samples when the file is read.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ten-seconds.csv"));
        vgyro::writeRecordingCsv(path.toStdString(), makeRecording(2, 10000, 1000.0), {});
        ReplaySettings settings;
        settings.filePath = path;
        settings.speed = 1.0;
        ReplayLiveSource source(settings);
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(source.state() == State::Running, 5000);
        std::uint64_t taken = 0;
        bool sawPartial = false;
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
        while (std::chrono::steady_clock::now() < until) {
            QCoreApplication::processEvents();
            // The counter first: samples are published before they are counted.
            const std::uint64_t frames = source.counters().frames;
            for (const LiveBlock& block : source.takeBlocks()) {
                taken += static_cast<std::uint64_t>(block.sampleCount());
            }
            // Everything published before the counter was read is taken by now.
            QVERIFY2(
                frames <= taken,
                qPrintable(QStringLiteral("%1 frames, %2 samples played").arg(frames).arg(taken)));
            sawPartial = sawPartial || (frames > 0 && frames < 10000);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        QVERIFY(sawPartial);
        source.stop();
    }

    void aBoardResetInACaptureIsASegmentPacedOnItsOwn() {
        // 0.5 s at 100 Hz, the board resets (counter and time back to 0), 0.5 s more: at 1x
        // the replay takes the 1 s the board took, and the blocks mark the reset once.
        const auto format = vgyro::FrameFormat::parse("ascii:gyros=1,counter=16,time");
        const vgyro::FrameEncoder encoder(format);
        std::vector<std::uint8_t> bytes;
        for (int segment = 0; segment < 2; ++segment) {
            for (int k = 0; k < 50; ++k) {
                const std::vector<double> rates{static_cast<double>(segment * 100 + k)};
                encoder.append({rates, static_cast<std::uint64_t>(k), k / 100.0, 0.0}, bytes);
            }
        }
        QTemporaryDir dir;
        const QString path = writeCapture(dir, QStringLiteral("reset.bin"), bytes);
        QVERIFY(!path.isEmpty());
        ReplaySettings settings;
        settings.filePath = path;
        settings.frameFormat = format;
        settings.speed = 1.0;
        ReplayLiveSource source(settings);
        const auto started = std::chrono::steady_clock::now();
        source.start();
        const std::vector<LiveBlock> blocks = collectToEnd(source);
        const double elapsedS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        QCOMPARE(source.state(), State::Finished);
        std::vector<Eigen::Index> starts;
        std::vector<double> rates;
        for (const LiveBlock& block : blocks) {
            for (const vgyro::LiveSegmentStart& start : block.segmentStarts) {
                starts.push_back(static_cast<Eigen::Index>(rates.size()) + start.sample);
                QCOMPARE(start.resetAfterS, 0.49);
            }
            for (Eigen::Index j = 0; j < block.sampleCount(); ++j) {
                rates.push_back(block.ratesDps(0, j));
            }
        }
        QCOMPARE(rates.size(), std::size_t{100});
        QCOMPARE(rates[50], 100.0);
        QCOMPARE(starts, std::vector<Eigen::Index>{50});
        // Segment 2 is paced from its own start: 0.49 s + 0.49 s of recorded time, not
        // released at once when its time 0 came after segment 1's 0.49 s.
        QVERIFY2(elapsedS >= 0.98, qPrintable(QString::number(elapsedS)));
        QVERIFY2(elapsedS < 5.0, qPrintable(QString::number(elapsedS)));
    }

    void problemsAreReported() {
        ReplaySettings settings;
        settings.filePath = QStringLiteral("/nonexistent/run.csv");
        ReplayLiveSource missing(settings);
        missing.start();
        QTRY_COMPARE_WITH_TIMEOUT(missing.state(), State::Failed, 5000);
        QVERIFY2(missing.stateMessage().contains(QStringLiteral("/nonexistent/run.csv")),
                 qPrintable(missing.stateMessage()));

        // A bad line names its file, line and column.
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("time_s,gyro1_dps,gyro2_dps\n0,1,2\n0.001,1,x\n");
        file.close();
        settings.filePath = bad;
        ReplayLiveSource broken(settings);
        broken.start();
        QTRY_COMPARE_WITH_TIMEOUT(broken.state(), State::Failed, 5000);
        QVERIFY2(broken.stateMessage().contains(QStringLiteral("bad.csv:3:3")),
                 qPrintable(broken.stateMessage()));

        // A raw capture without time field or sample rate has nothing to pace by.
        ReplaySettings raw;
        raw.filePath = QStringLiteral("capture.bin");
        raw.frameFormat = vgyro::FrameFormat::parse("binary:gyros=2,type=int16");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ReplayLiveSource{raw});
        raw.nominalFsHz = 100.0;
        raw.speed = -1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ReplayLiveSource{raw});
    }

    void stopDuringAReplayEndsIt() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("long.csv"));
        vgyro::writeRecordingCsv(path.toStdString(), makeRecording(2, 20000, 100.0), {});
        ReplaySettings settings;
        settings.filePath = path;
        ReplayLiveSource source(settings); // 200 s at 1x
        source.start();
        QTRY_COMPARE_WITH_TIMEOUT(source.state(), State::Running, 5000);
        source.stop();
        QCOMPARE(source.state(), State::Idle);
        const std::vector<LiveBlock> blocks = source.takeBlocks();
        Eigen::Index samples = 0;
        for (const LiveBlock& block : blocks) {
            samples += block.sampleCount();
        }
        QVERIFY(samples < 20000);
    }
};

QTEST_GUILESS_MAIN(ReplayLiveSourceTest)
#include "replay_live_source_test.moc"
