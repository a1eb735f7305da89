// The live filters' thread: its statistics arrive about once a second and agree with the
// core's report over the same samples, a q_omega change applies from the next block (and
// re-filtering the history applies it to all), and the frames' decimation to pixel columns
// keeps every column's extremes.

#include "core/analysis/fusion_report.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/pipeline/live_frame.hpp"
#include "core/sim/array_simulator.hpp"
#include "core/sim/rate_profile.hpp"
#include "tests/ui/hand_fed_source.hpp"
#include "ui/fusion/live_fusion.hpp"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>
#include <cmath>
#include <limits>

using namespace vgyro;
using namespace vgyro::ui;

using vgyro::test::HandFedSource;

namespace {

constexpr int kGyros = 4;
constexpr double kFsHz = 200.0;

const GyroArrayModel& arrayModel() {
    static const GyroArrayModel array = GyroArrayModel::identical(kGyros, kFsHz, 6.2, 100.0);
    return array;
}

// durationS of the array on a 0.5 Hz swing of 20 deg/s, with its true rate as reference.
Recording simulated(double durationS) {
    return simulateArray({arrayModel(), RateProfile::sine(20.0, 0.5), durationS, 3, {}});
}

// Samples first .. first + count - 1 of a recording as the block a source delivers.
LiveBlock blockOf(const Recording& r, Eigen::Index first, Eigen::Index count) {
    LiveBlock block;
    block.timeS = r.timeS.segment(first, count).values();
    block.ratesDps = r.ratesDps.middleCols(first, count);
    block.referenceDps = r.referenceDps->segment(first, count);
    for (Eigen::Index k = first; k < first + count; ++k) {
        block.sampleIndex.push_back(static_cast<std::uint64_t>(k));
    }
    return block;
}

const EstimateRow& rowNamed(const FusionReport& report, const std::string& label) {
    for (const EstimateRow& row : report.rows) {
        if (row.label == label) {
            return row;
        }
    }
    throw std::runtime_error("no row " + label);
}

bool close(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// The newest frame once `count` samples are filtered, null when that takes over 10 s.
FusionResultPtr waitForFiltered(const LiveFusion& fusion, Eigen::Index count) {
    FusionResultPtr frame;
    const bool filtered = QTest::qWaitFor(
        [&] {
            frame = fusion.latestFrame().samples;
            return frame && frame->request.recording->sampleCount() == count;
        },
        10000);
    return filtered ? frame : nullptr;
}

} // namespace

class LiveFusionTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void statisticsArriveAboutOnceASecondAndMatchTheCoreReport() {
        constexpr double kDurationS = 5.0;
        constexpr Eigen::Index kBlockSamples = 10; // 50 ms at 200 Hz
        constexpr double kWindowS = 2.0;
        constexpr double kQOmega = 1e3;
        const Recording recording = simulated(kDurationS);
        auto source = std::make_shared<HandFedSource>();
        LiveFusion fusion(source);
        fusion.configure(arrayModel(), {}, kQOmega);
        fusion.setReference({ReferenceSignal::recordingColumn()});
        fusion.setWindowS(kWindowS);

        std::vector<double> arrivalsS;
        FusionResultPtr last;
        QElapsedTimer clock;
        connect(&fusion, &LiveFusion::statisticsReady, this, [&](const FusionResultPtr& result) {
            arrivalsS.push_back(static_cast<double>(clock.elapsed()) * 1e-3);
            last = result;
        });
        // The board at its own pace: a block every 50 ms.
        Eigen::Index sent = 0;
        QTimer board;
        connect(&board, &QTimer::timeout, this, [&] {
            const Eigen::Index count = std::min(kBlockSamples, recording.sampleCount() - sent);
            if (count > 0) {
                source->publish(blockOf(recording, sent, count));
                sent += count;
            }
        });
        clock.start();
        board.start(50);
        QTRY_VERIFY_WITH_TIMEOUT(sent == recording.sampleCount(), 20000);
        const std::size_t whileStreaming = arrivalsS.size();
        QTest::qWait(1500); // the last statistics, of every sample
        board.stop();

        // About one per second of stream (timers on a busy machine: a generous band).
        const double streamedS = static_cast<double>(clock.elapsed()) * 1e-3 - 1.5;
        QVERIFY2(whileStreaming >= 3 && static_cast<double>(whileStreaming) <= streamedS + 2,
                 qPrintable(QStringLiteral("%1 in %2 s").arg(whileStreaming).arg(streamedS)));
        for (std::size_t i = 1; i < whileStreaming; ++i) {
            const double gapS = arrivalsS[i] - arrivalsS[i - 1];
            QVERIFY2(gapS > 0.5 && gapS < 2.5, qPrintable(QString::number(gapS)));
        }

        // The last window: every sample within 2 s of the newest.
        QVERIFY(last);
        const Recording& window = *last->request.recording;
        const Eigen::Index total = recording.sampleCount();
        const auto windowSamples = static_cast<Eigen::Index>(kWindowS * kFsHz) + 1;
        QCOMPARE(window.sampleCount(), windowSamples);
        QCOMPARE(window.timeS(window.sampleCount() - 1), recording.timeS(total - 1));
        QCOMPARE(last->request.qOmega, kQOmega);

        // The core's report: both filters over the whole stream, statistics over the window.
        FusionReportSpec spec{arrayModel(),
                              {},
                              ReferenceSignal::recordingColumn(),
                              {kQOmega},
                              SampleSpan{total - windowSamples, windowSamples}};
        const FusionReport core = fusionReport(recording, spec);
        for (const std::string label : {"direct", "differencing", "gyro1", "mean of gyros"}) {
            const EstimateRow& live = rowNamed(last->report, label);
            const EstimateRow& expected = rowNamed(core, label);
            QVERIFY2(live.error && expected.error, label.c_str());
            QVERIFY2(close(live.error->rmsErrorDps, expected.error->rmsErrorDps), label.c_str());
            QVERIFY2(close(live.error->errorStdDps, expected.error->errorStdDps), label.c_str());
            QVERIFY2(close(live.error->meanErrorDps, expected.error->meanErrorDps), label.c_str());
            QCOMPARE(live.error->sampleCount, static_cast<std::size_t>(windowSamples));
        }
        // And gyro 1's RMS error straight from the samples.
        const Eigen::VectorXd error = recording.ratesDps.row(0).tail(windowSamples).transpose() -
                                      recording.referenceDps->tail(windowSamples);
        QVERIFY(close(rowNamed(last->report, "gyro1").error->rmsErrorDps,
                      std::sqrt(error.squaredNorm() / static_cast<double>(windowSamples))));
        QVERIFY(last->bandwidth.hz.has_value());
    }

    void aQOmegaChangeAppliesFromTheNextBlockAndRefilteringToAll() {
        const Recording recording = simulated(2.0);
        const Eigen::Index half = recording.sampleCount() / 2;
        auto source = std::make_shared<HandFedSource>();
        LiveFusion fusion(source);
        fusion.setWindowS(100.0);
        fusion.configure(arrayModel(), {}, 1e4);
        source->publish(blockOf(recording, 0, half));
        QVERIFY(waitForFiltered(fusion, half));
        fusion.setQOmega(10.0);
        source->publish(blockOf(recording, half, recording.sampleCount() - half));
        const FusionResultPtr frame = waitForFiltered(fusion, recording.sampleCount());
        QVERIFY(frame);
        QCOMPARE(frame->request.qOmega, 10.0);

        // One filter, q_omega changed between the blocks.
        DirectFilter direct(arrayModel(), 1e4);
        Eigen::VectorXd expected(recording.sampleCount());
        direct.process(recording.ratesDps.leftCols(half), expected.head(half));
        direct.setQOmega(10.0);
        direct.process(recording.ratesDps.rightCols(recording.sampleCount() - half),
                       expected.tail(recording.sampleCount() - half));
        QVERIFY(frame->directDps->isApprox(expected, 1e-12));

        // Re-filtered: q_omega = 10 from the first sample.
        fusion.refilterHistory();
        DirectFilter again(arrayModel(), 10.0);
        Eigen::VectorXd all(recording.sampleCount());
        again.process(recording.ratesDps, all);
        QTRY_VERIFY_WITH_TIMEOUT(fusion.latestFrame().samples->directDps->isApprox(all, 1e-12),
                                 10000);
        // The differencing model has no q_omega: the same either way.
        DifferencingFilter differencing(arrayModel());
        Eigen::VectorXd differencingDps(recording.sampleCount());
        differencing.process(recording.ratesDps, differencingDps);
        QVERIFY(fusion.latestFrame().samples->differencingDps->isApprox(differencingDps, 1e-12));
    }

    void framesDecimateToTheExtremesOfEveryPixelColumn() {
        // 1000 samples over 10 columns, samples 300..399 missing (column 3 empty).
        constexpr int kColumns = 10;
        std::vector<Eigen::Index> kept;
        for (Eigen::Index k = 0; k < 1000; ++k) {
            if (k < 300 || k >= 400) {
                kept.push_back(k);
            }
        }
        const auto n = static_cast<Eigen::Index>(kept.size());
        auto recording = std::make_shared<Recording>();
        recording->fsHz = 100.0;
        Eigen::VectorXd timeS(n);
        recording->ratesDps.resize(2, n);
        Eigen::VectorXd direct(n);
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto k = static_cast<double>(kept[static_cast<std::size_t>(j)]);
            timeS(j) = k / 100.0;
            recording->ratesDps(0, j) = std::sin(0.05 * k);
            recording->ratesDps(1, j) = -k; // falling: the high value comes first
            direct(j) = j == 5 ? std::nan("") : std::cos(0.3 * k);
        }
        recording->timeS = timeS;
        recording->channelNames = Recording::defaultChannelNames(2);
        auto full = std::make_shared<FusionResult>();
        full->request.recording = recording;
        full->directDps = std::make_shared<const Eigen::VectorXd>(direct);
        full->differencingDps = std::make_shared<const Eigen::VectorXd>(direct);

        const FusionResultPtr display = decimateToColumns(full, kColumns);
        const Recording& shown = *display->request.recording;
        QCOMPARE(shown.sampleCount(), Eigen::Index{2 * (kColumns - 1)});
        // Column c spans [c, c + 1) * 0.999 s; the last sample belongs to the last column.
        const double widthS = 9.99 / kColumns;
        for (Eigen::Index p = 0; p < shown.sampleCount(); p += 2) {
            const auto column = static_cast<int>(std::floor(shown.timeS(p) / widthS));
            QVERIFY(column != 3);
            QVERIFY(shown.timeS(p) < shown.timeS(p + 1));
            constexpr double kInfinity = std::numeric_limits<double>::infinity();
            double low0 = kInfinity, high0 = -kInfinity, lowD = kInfinity, highD = -kInfinity;
            for (Eigen::Index j = 0; j < n; ++j) {
                const int c = std::min(kColumns - 1,
                                       static_cast<int>(std::floor(recording->timeS(j) / widthS)));
                if (c == column) {
                    low0 = std::min(low0, recording->ratesDps(0, j));
                    high0 = std::max(high0, recording->ratesDps(0, j));
                    if (std::isfinite(direct(j))) {
                        lowD = std::min(lowD, direct(j));
                        highD = std::max(highD, direct(j));
                    }
                }
            }
            const auto pair = [](double a, double b) {
                return std::pair{std::min(a, b), std::max(a, b)};
            };
            QCOMPARE(pair(shown.ratesDps(0, p), shown.ratesDps(0, p + 1)), std::pair(low0, high0));
            QCOMPARE(pair((*display->directDps)(p), (*display->directDps)(p + 1)),
                     std::pair(lowD, highD));
            QVERIFY(shown.ratesDps(1, p) > shown.ratesDps(1, p + 1)); // in time order
        }
        // Few samples per column: the frame as it is.
        QCOMPARE(decimateToColumns(full, 1000).get(), full.get());
    }
};

QTEST_GUILESS_MAIN(LiveFusionTest)
#include "live_fusion_test.moc"
