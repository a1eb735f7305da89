// Live mode of the main window: a pseudo-terminal plays an array board, the serial source
// reads its slave side, and the samples show up in the live plots and the statistics.

#include "core/stream/frame_encoder.hpp"
#include "core/stream/frame_format.hpp"
#include "tests/ui/pty_pair.hpp"
#include "ui/fusion/live_fusion.hpp"
#include "ui/live/serial_live_source.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"

#include <QLabel>
#include <QStandardPaths>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <thread>

using namespace vgyro;
using namespace vgyro::ui;

class LiveWindowTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aPtyStreamShowsUpInTheLivePlotsAndTable() {
        constexpr int kSamples = 2000;
        constexpr int kGyros = 4;
        constexpr double kFsHz = 200.0;
        const FrameFormat format =
            FrameFormat::parse("ascii:gyros=4,sep=comma,counter,time,reference,scale=1");
        test::PtyPair pty;
        SerialSettings settings;
        settings.portName = QString::fromStdString(pty.slavePath());
        settings.frameFormat = format;
        settings.autoReconnect = false; // the unplug at the end ends the session
        auto source = std::make_shared<SerialLiveSource>(settings);

        MainWindow window;
        window.show();
        // A recording first: live, the title names the stream, not the recording.
        window.simulate(QStringLiteral("table2-constant"), 1);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), 60000);
        QVERIFY(window.windowTitle().contains(QStringLiteral("table2-constant")));
        window.startLive(source);
        QCOMPARE(window.windowTitle(),
                 QStringLiteral("vgyro - live: %1").arg(source->description()));
        source->start();
        QTRY_COMPARE_WITH_TIMEOUT(source->state(), LiveSource::State::Running, 10000);

        // The board: a 1 Hz swing of 30 deg/s, each gyro off by its own constant bias.
        const auto play = [&](int first, int count) {
            const FrameEncoder encoder(format);
            std::vector<std::uint8_t> bytes;
            for (int k = first; k < first + count; ++k) {
                const double t = k / kFsHz;
                const double rate = 30.0 * std::sin(2.0 * std::numbers::pi * t);
                std::vector<double> gyros;
                for (int g = 0; g < kGyros; ++g) {
                    gyros.push_back(rate + 0.1 * (g + 1));
                }
                encoder.append({gyros, static_cast<std::uint64_t>(k), t, rate}, bytes);
                if (k % 50 == 49) {
                    pty.write(bytes);
                    bytes.clear();
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                }
            }
        };
        std::thread board(play, 0, kSamples);
        board.join();

        QTRY_COMPARE_WITH_TIMEOUT(source->counters().frames, std::uint64_t{kSamples}, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.lastResult() && window.lastResult()->request.recording->timeS(
                                       window.lastResult()->request.recording->sampleCount() - 1) ==
                                       (kSamples - 1) / kFsHz,
            20000);
        QVERIFY(window.isLive());
        const FusionResultPtr shown = window.lastResult();
        // The 10 s window of a 200 Hz stream, sample for sample.
        QCOMPARE(shown->request.recording->sampleCount(), Eigen::Index{2000});
        QCOMPARE(shown->request.recording->fsHz, kFsHz);
        QCOMPARE(window.timeView()->rawPlot()->curveTitles().size(), kGyros);
        QVERIFY(window.timeView()->fusedPlot()->curveTitles().contains(QStringLiteral("direct")));
        // The adaptive model (on by default) runs live too: its curve and its q_omega plot.
        QVERIFY(shown->adaptiveDps && shown->adaptiveQOmegaDegH);
        QVERIFY(window.timeView()->fusedPlot()->curveTitles().contains(QStringLiteral("adaptive")));
        QCOMPARE(window.timeView()->qOmegaPlot()->curveTitles(),
                 QStringList{QStringLiteral("adaptive")});
        // The mean bias 0.25 deg/s stays in every fused estimate; the errors are about it.
        QVERIFY(!estimateErrorView(shown, FusedModel::Direct).empty());
        QTRY_VERIFY_WITH_TIMEOUT(window.statisticsModel()->rowCount() > 0, 5000);
        QCOMPARE(window.statisticsModel()->data(window.statisticsModel()->index(0, 0)).toString(),
                 QStringLiteral("direct"));

        // A q_omega change reaches the live filters with the next block.
        const double before = shown->request.qOmega;
        QVERIFY(before != 100.0);
        window.filterPanel()->setQOmega(100.0);
        emit window.filterPanel()->qOmegaChanged(100.0);
        std::thread more(play, kSamples, 200);
        more.join();
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult()->request.qOmega == 100.0, 5000);
        // The statistics of the 10 s window (1 s .. 11 s) say that the direct model's
        // estimates before sample 2000 (10.0 s at 200 Hz) have the old q_omega.
        auto* span = window.findChild<QLabel*>(QStringLiteral("statisticsSpan"));
        QVERIFY(span != nullptr);
        const QString mixed = QStringLiteral("window mixed: direct with q_omega 100 deg/h since "
                                             "10.0 s, %1 deg/h before")
                                  .arg(before, 0, 'g', 4);
        QTRY_VERIFY2_WITH_TIMEOUT(span->text().contains(mixed), qPrintable(span->text()), 5000);
        // Switched off, the live history is filtered again without it.
        window.filterPanel()->adaptiveModel()->setChecked(false);
        QTRY_VERIFY_WITH_TIMEOUT(!window.lastResult()->adaptiveDps, 5000);
        QVERIFY(window.timeView()->qOmegaPlot()->curveTitles().isEmpty());
        // That re-filtered the whole history with 100 deg/h: the window is one q_omega again.
        std::thread after(play, kSamples + 200, 200);
        after.join();
        QTRY_VERIFY2_WITH_TIMEOUT(!span->text().contains(QStringLiteral("mixed")) &&
                                      span->text().contains(QStringLiteral("live stream")),
                                  qPrintable(span->text()), 5000);

        pty.closeMaster();
        QTRY_VERIFY_WITH_TIMEOUT(source->state() == LiveSource::State::Failed ||
                                     source->state() == LiveSource::State::Idle,
                                 10000);
        window.stopLive();
        source->stop();
    }
};

QTEST_MAIN(LiveWindowTest)
#include "live_window_test.moc"
