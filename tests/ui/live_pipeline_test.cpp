// The pieces behind every live source: the queue of LiveSource (coalesced blocksReady,
// bounded size), the StreamDecoder's time axes and counters, and LiveRecorder's files.

#include "core/io/csv_reader.hpp"
#include "core/stream/frame_encoder.hpp"
#include "tests/ui/hand_fed_source.hpp"
#include "ui/live/live_recorder.hpp"
#include "ui/live/stream_decoder.hpp"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>

using vgyro::LiveBlock;
using vgyro::ui::LiveSource;
using vgyro::ui::StreamDecoder;
using vgyro::ui::TimeBase;
using namespace std::chrono_literals;

using vgyro::test::HandFedSource;

namespace {

LiveBlock blockOf(Eigen::Index samples, double firstRateDps) {
    LiveBlock block;
    block.timeS = Eigen::VectorXd::LinSpaced(samples, 0.0, static_cast<double>(samples - 1));
    block.ratesDps = Eigen::MatrixXd::Constant(2, samples, firstRateDps);
    block.sampleIndex.assign(static_cast<std::size_t>(samples), 0);
    return block;
}

std::vector<std::uint8_t> asciiFrames(const vgyro::FrameFormat& format, int first, int count) {
    const vgyro::FrameEncoder encoder(format);
    std::vector<std::uint8_t> bytes;
    std::vector<double> rates(static_cast<std::size_t>(format.gyroCount));
    for (int k = first; k < first + count; ++k) {
        std::fill(rates.begin(), rates.end(), 0.5 * k);
        vgyro::StreamSample sample;
        sample.ratesDps = rates;
        sample.counter = static_cast<std::uint64_t>(k);
        sample.timeS = 100.0 + 0.25 * k;
        encoder.append(sample, bytes);
    }
    return bytes;
}

} // namespace

class LivePipelineTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void blocksReadyIsEmittedOnceUntilTaken() {
        HandFedSource source;
        QSignalSpy ready(&source, &LiveSource::blocksReady);
        source.publish(blockOf(3, 1.0));
        source.publish(blockOf(4, 2.0));
        source.publish(LiveBlock{}); // empty blocks are not queued
        QCOMPARE(ready.size(), 1);
        const std::vector<LiveBlock> taken = source.takeBlocks();
        QCOMPARE(taken.size(), 2U);
        QCOMPARE(taken[0].sampleCount(), 3);
        QCOMPARE(taken[1].ratesDps(1, 3), 2.0);
        QVERIFY(source.takeBlocks().empty());
        source.publish(blockOf(1, 3.0));
        QCOMPARE(ready.size(), 2);
    }

    void anUntakenQueueDropsItsOldestBlocksAndCountsThem() {
        HandFedSource source;
        const Eigen::Index blockSamples = LiveSource::maxQueuedSamples() / 4;
        for (int b = 0; b < 6; ++b) {
            source.publish(blockOf(blockSamples, b));
        }
        // 6 quarter-queues published: the 2 oldest did not fit.
        QCOMPARE(source.counters().discardedSamples, static_cast<std::uint64_t>(2 * blockSamples));
        const std::vector<LiveBlock> taken = source.takeBlocks();
        QCOMPARE(taken.size(), 4U);
        QCOMPARE(taken.front().ratesDps(0, 0), 2.0);
        QCOMPARE(taken.back().ratesDps(0, 0), 5.0);
    }

    void timeAxisFollowsWhatTheStreamOffers() {
        const auto t0 = StreamDecoder::Clock::now();
        const auto withTime = vgyro::FrameFormat::parse("ascii:gyros=2,counter,time");
        StreamDecoder device(withTime, 1000.0, t0);
        QCOMPARE(device.timeBase(), TimeBase::DeviceTime);
        device.feed(asciiFrames(withTime, 0, 3), t0 + 1ms);
        LiveBlock block = device.takeBlock();
        QCOMPARE(block.timeS, Eigen::Vector3d(100.0, 100.25, 100.5).eval());
        QCOMPARE(block.ratesDps(1, 2), 1.0);

        // Sample index / fs, with a gap where the counter skips samples 3 and 4.
        const auto withCounter = vgyro::FrameFormat::parse("ascii:gyros=2,counter");
        StreamDecoder indexed(withCounter, 200.0, t0);
        QCOMPARE(indexed.timeBase(), TimeBase::SampleIndex);
        std::vector<std::uint8_t> bytes = asciiFrames(withCounter, 0, 3);
        const std::vector<std::uint8_t> later = asciiFrames(withCounter, 5, 2);
        bytes.insert(bytes.end(), later.begin(), later.end());
        indexed.feed(bytes, t0 + 1ms);
        block = indexed.takeBlock();
        QCOMPARE(block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 5, 6}));
        QCOMPARE(block.timeS[3], 5.0 / 200.0);
        QCOMPARE(indexed.takeCountIncrements().droppedSamples, 2U);

        // Arrival: the 2 samples completed by a read at 10 ms after one at 4 ms are spread
        // over (4, 10] ms: 7 and 10 ms.
        const auto plain = vgyro::FrameFormat::parse("ascii:gyros=2");
        StreamDecoder arrival(plain, 0.0, t0);
        QCOMPARE(arrival.timeBase(), TimeBase::Arrival);
        const std::vector<std::uint8_t> two = asciiFrames(plain, 0, 2);
        const std::vector<std::uint8_t> head(two.begin(), two.begin() + 2);
        const std::vector<std::uint8_t> rest(two.begin() + 2, two.end());
        arrival.feed(head, t0 + 4ms); // no line complete yet
        QCOMPARE(arrival.pendingSampleCount(), 0);
        arrival.feed(rest, t0 + 10ms);
        block = arrival.takeBlock();
        QCOMPARE(block.sampleCount(), 2);
        QCOMPARE(block.timeS[0], 0.007);
        QCOMPARE(block.timeS[1], 0.010);
        QVERIFY(block.arrival == t0 + 10ms);
    }

    void countersGrowByWhatEachCallSaw() {
        const auto format =
            vgyro::FrameFormat::parse("binary:gyros=2,type=int16,counter=8,checksum=xor");
        StreamDecoder decoder(format, 100.0, StreamDecoder::Clock::now());
        std::vector<std::uint8_t> bytes;
        const vgyro::FrameEncoder encoder(format);
        const std::vector<double> rates = {1.0, 2.0};
        for (std::uint64_t k = 0; k < 4; ++k) {
            encoder.append({rates, k, 0.0, 0.0}, bytes);
        }
        bytes[format.binaryFrameBytes() + 3] ^= 0x40U; // a value byte of frame 1 (of 0..3)
        decoder.feed(bytes, StreamDecoder::Clock::now());
        vgyro::ui::LiveCounters counts = decoder.takeCountIncrements();
        QCOMPARE(counts.bytes, static_cast<std::uint64_t>(bytes.size()));
        QCOMPARE(counts.frames, 3U);
        QCOMPARE(counts.checksumFailures, 1U);
        QCOMPARE(counts.droppedSamples, 1U); // counter 1 is missing between 0 and 2
        counts = decoder.takeCountIncrements();
        QCOMPARE(counts.bytes, 0U);
        QCOMPARE(counts.frames, 0U);
    }

    void aReopenedPortStartsOneSegmentBeforeTheNextSample() {
        // Device time 100 + 0.25 k s for counter k (asciiFrames).
        const auto format = vgyro::FrameFormat::parse("ascii:gyros=2,counter,time");
        const auto t0 = StreamDecoder::Clock::now();
        StreamDecoder decoder(format, 0.0, t0);
        decoder.feed(asciiFrames(format, 0, 4), t0 + 10ms);
        // Lost twice with no sample between: one segment, its gap the sum.
        decoder.breakOff(0.5, t0 + 600ms);
        QCOMPARE(decoder.pendingGapS(), 0.5);
        decoder.breakOff(0.25, t0 + 900ms);
        QCOMPARE(decoder.pendingGapS(), 0.75);
        // Counters 10..12 after the reopen count no dropped samples; then the board resets
        // (counter and time back to 0 and 100 s).
        decoder.feed(asciiFrames(format, 10, 3), t0 + 910ms);
        QCOMPARE(decoder.pendingGapS(), 0.0);
        decoder.feed(asciiFrames(format, 0, 2), t0 + 920ms);
        const LiveBlock block = decoder.takeBlock();
        QCOMPARE(block.sampleCount(), 9);
        using vgyro::LiveSegmentStart;
        using vgyro::SegmentCause;
        const std::vector<LiveSegmentStart> expected{
            {4, 100.0 + 0.25 * 3, SegmentCause::PortReopened, 0.75},
            {7, 100.0 + 0.25 * 12, SegmentCause::BoardReset, 0.0}};
        QCOMPARE(block.segmentStarts, expected);
        QCOMPARE(block.sampleIndex, (std::vector<std::uint64_t>{0, 1, 2, 3, 0, 1, 2, 0, 1}));
        QCOMPARE(decoder.takeCountIncrements().droppedSamples, 0U);
        QCOMPARE(decoder.lastTakenTimeS(), 100.25);
    }

    void recorderWritesWholeLinesAndNeverOverwrites() {
        QTemporaryDir dir;
        const vgyro::ui::RecordingHeader header{
            QStringLiteral("test source"), "ascii:gyros=2", "sample index / 10 Hz", 10.0, 2, true};
        vgyro::ui::LiveRecorder first(dir.path(), header);
        vgyro::ui::LiveRecorder second(dir.path(), header); // same second, other name
        QVERIFY(first.csvPath() != second.csvPath());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 4);

        LiveBlock block = blockOf(5, 0.125);
        block.timeS = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);
        block.referenceDps = Eigen::VectorXd::Constant(5, -3.5);
        first.appendSamples(block);
        const std::array<std::uint8_t, 3> raw = {1, 2, 3};
        first.appendRaw(raw);
        // Nothing is on disk before the flush but the header.
        QCOMPARE(QFileInfo(first.rawPath()).size(), 0);
        first.flush();
        QCOMPARE(first.samplesWritten(), 5U);
        QCOMPARE(QFileInfo(first.rawPath()).size(), 3);
        const vgyro::CsvReadResult read = vgyro::readCsvFile(first.csvPath().toStdString(), {});
        QCOMPARE(read.recording.sampleCount(), 5);
        QCOMPARE(read.recording.fsHz, 10.0);
        QCOMPARE(read.recording.ratesDps(1, 4), 0.125);
        QCOMPARE((*read.recording.referenceDps)[2], -3.5);

        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, first.appendSamples(LiveBlock{}));
        first.close();
        QVERIFY_THROWS_EXCEPTION(std::logic_error, first.appendRaw(raw));
    }
};

QTEST_GUILESS_MAIN(LivePipelineTest)
#include "live_pipeline_test.moc"
