// Every plot drawn with real core data, written as PNGs into the build tree for review
// (VGYRO_PLOTS_GALLERY_DIR): the paper's turntable swing recording (raw channels, fused
// rates, errors), the Bode plot of both models, and the Allan deviation of a static
// recording with its noise fit.

#include "core/analysis/allan.hpp"
#include "core/analysis/frequency_response.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/analysis/noise_fit.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/model/units.hpp"
#include "core/sim/scenarios.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/plots/allan_plot.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/plots/time_plot.hpp"

#include <QDir>
#include <QImage>
#include <QtTest>
#include <cmath>
#include <memory>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <vector>

using vgyro::SeriesView;
using vgyro::ui::PlotStyle;
using vgyro::ui::SeriesRole;
using vgyro::ui::TimeCurve;

namespace {

// 1000 x 500 pixels at the widgets' own 96 dpi: the export looks like the window.
const vgyro::ui::PlotExportSettings pngSettings{264.6, 132.3, 96};

// The results a fusion run publishes: immutable, shared by every view of them.
struct SwingResults {
    vgyro::Recording recording;
    Eigen::VectorXd directDps;
    Eigen::VectorXd differencingDps;
    Eigen::VectorXd meanDps;
    Eigen::VectorXd directErrorDps;
    Eigen::VectorXd differencingErrorDps;
    Eigen::VectorXd meanErrorDps;
    double qOmega = 0.0;
};

std::shared_ptr<const SwingResults> fuseSwing() {
    auto results = std::make_shared<SwingResults>();
    const vgyro::Scenario scenario = vgyro::scenario("table5-turntable-swing", 5);
    results->recording = vgyro::simulateArray(scenario.spec);
    results->qOmega = 1e4;
    vgyro::DirectFilter direct(scenario.spec.array, results->qOmega);
    vgyro::DifferencingFilter differencing(scenario.spec.array);
    results->directDps = vgyro::runFilter(direct, results->recording);
    results->differencingDps = vgyro::runFilter(differencing, results->recording);
    results->meanDps = results->recording.ratesDps.colwise().mean().transpose();
    const Eigen::VectorXd& reference = *results->recording.referenceDps;
    results->directErrorDps = results->directDps - reference;
    results->differencingErrorDps = results->differencingDps - reference;
    results->meanErrorDps = results->meanDps - reference;
    return results;
}

SeriesView vectorView(const std::shared_ptr<const SwingResults>& results,
                      const Eigen::VectorXd& values) {
    return {results, results->recording.timeS.ref(), values.data(), values.size(), 1};
}

// Row `gyro` of the N x K column-major rate matrix: stride N.
SeriesView gyroView(const std::shared_ptr<const SwingResults>& results, int gyro) {
    const Eigen::MatrixXd& rates = results->recording.ratesDps;
    return {results, results->recording.timeS.ref(), rates.data() + gyro, rates.cols(),
            rates.rows()};
}

// q_omega as the paper writes it: 1e4.
QString qLabel(double qOmega) {
    return QStringLiteral("1e%1").arg(std::lround(std::log10(qOmega)));
}

QString galleryPath(const QString& name) {
    QDir().mkpath(QStringLiteral(VGYRO_PLOTS_GALLERY_DIR));
    return QDir(QStringLiteral(VGYRO_PLOTS_GALLERY_DIR)).filePath(name);
}

void exportAndCheck(QwtPlot& plot, const QString& name) {
    const QString path = galleryPath(name);
    vgyro::ui::exportPlot(plot, path, pngSettings);
    QImage image;
    QVERIFY(image.load(path, "PNG"));
    const vgyro::ui::PixelSize size = vgyro::ui::plotExportPixelSize(pngSettings);
    QCOMPARE(image.size(), QSize(size.width, size.height));
    qInfo("wrote %s", qPrintable(path));
}

} // namespace

class PlotsGalleryTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void timePlotsOfTheTurntableSwing() {
        const std::shared_ptr<const SwingResults> results = fuseSwing();
        const int gyros = results->recording.gyroCount();
        const QString direct = QStringLiteral("direct q=%1 deg/h").arg(qLabel(results->qOmega));

        vgyro::ui::TimePlot raw(QStringLiteral("rate"), QStringLiteral("deg/s"));
        raw.setTitle(QStringLiteral("Raw gyro channels"));
        std::vector<TimeCurve> rawCurves;
        for (int g = 0; g < gyros; ++g) {
            rawCurves.push_back({QString::fromStdString(
                                     results->recording.channelNames[static_cast<std::size_t>(g)]),
                                 gyroView(results, g), PlotStyle::channelColor(g), 1.0, true,
                                 nullptr});
        }
        raw.setCurves(rawCurves);

        vgyro::ui::TimePlot fused(QStringLiteral("rate"), QStringLiteral("deg/s"));
        fused.setTitle(QStringLiteral("Fused rates"));
        fused.setCurves({
            {QStringLiteral("reference"), vectorView(results, *results->recording.referenceDps),
             PlotStyle::roleColor(SeriesRole::Reference), 1.5, true, nullptr},
            {QStringLiteral("gyro1"), gyroView(results, 0), PlotStyle::channelColor(0), 1.0, true,
             nullptr},
            {QStringLiteral("mean of gyros"), vectorView(results, results->meanDps),
             PlotStyle::roleColor(SeriesRole::MeanOfGyros), 1.0, true, nullptr},
            {QStringLiteral("differencing"), vectorView(results, results->differencingDps),
             PlotStyle::roleColor(SeriesRole::Differencing), 1.0, true, nullptr},
            {direct, vectorView(results, results->directDps),
             PlotStyle::roleColor(SeriesRole::Direct), 1.0, true, nullptr},
        });

        vgyro::ui::TimePlot errors(QStringLiteral("error"), QStringLiteral("deg/s"));
        errors.setTitle(QStringLiteral("Errors against the reference"));
        errors.setCurves({
            {QStringLiteral("mean of gyros"), vectorView(results, results->meanErrorDps),
             PlotStyle::roleColor(SeriesRole::MeanOfGyros), 1.0, true, nullptr},
            {QStringLiteral("differencing"), vectorView(results, results->differencingErrorDps),
             PlotStyle::roleColor(SeriesRole::Differencing), 1.0, true, nullptr},
            {direct, vectorView(results, results->directErrorDps),
             PlotStyle::roleColor(SeriesRole::Direct), 1.0, true, nullptr},
        });

        // The three plots share one time axis; a zoom to 10..14 s shows on all.
        vgyro::ui::TimeAxisGroup group;
        for (vgyro::ui::TimePlot* plot : {&raw, &fused, &errors}) {
            plot->resize(1000, 500);
            plot->replot();
            QCOMPARE(plot->visibleTimeRange().t1S,
                     results->recording.timeS(results->recording.timeS.size() - 1));
            group.addPlot(plot);
        }
        exportAndCheck(raw, QStringLiteral("time-raw.png"));
        group.setRange(10.0, 14.0);
        exportAndCheck(fused, QStringLiteral("time-fused-zoomed.png"));
        exportAndCheck(errors, QStringLiteral("time-errors-zoomed.png"));

        // The readout at 12 s names every curve with its value at the nearest sample.
        const Eigen::Index k = std::lround(12.0 * results->recording.fsHz);
        const QString readout = fused.readoutAtTime(12.0);
        QVERIFY2(
            readout.contains(
                QStringLiteral("%1: %2 deg/s").arg(direct).arg(results->directDps(k), 0, 'g', 6)),
            qPrintable(readout));

        // An error plot without a reference says so.
        vgyro::ui::TimePlot noReference(QStringLiteral("error"), QStringLiteral("deg/s"));
        noReference.setTitle(QStringLiteral("Errors against the reference"));
        noReference.setEmptyText(QStringLiteral("no reference: errors need a reference"));
        noReference.setCurves({});
        QVERIFY(noReference.isShowingEmptyText());
        exportAndCheck(noReference, QStringLiteral("time-errors-no-reference.png"));
    }

    void bodeOfBothModels() {
        const vgyro::Scenario scenario = vgyro::scenario("table5-turntable-swing", 5);
        const vgyro::GyroArrayModel& array = scenario.spec.array;
        const std::vector<double> f = vgyro::logSpacedFrequencies(1e-4, 0.5 * array.fsHz(), 50);
        const double current = 1e4;
        std::vector<vgyro::ui::BodeCurveSpec> specs;
        std::vector<vgyro::ui::BandwidthMarker> markers;
        const QColor directColor = PlotStyle::roleColor(SeriesRole::Direct);
        for (const double q : {1e2, 1e3, 1e4, 1e5, 1e6}) {
            const vgyro::DiscreteResponse response = vgyro::discreteDirectResponse(array, q);
            const vgyro::BodeCurve c = vgyro::bode(response, f);
            specs.push_back({QStringLiteral("direct q=%1").arg(qLabel(q)), c.frequencyHz,
                             c.magnitudeDb, c.phaseDeg, directColor, q == current});
            if (q == current) {
                if (const auto bw = vgyro::bandwidthHz(response)) {
                    markers.push_back(
                        {QStringLiteral("direct q=%1: %2 Hz").arg(qLabel(q)).arg(*bw, 0, 'g', 3),
                         *bw, directColor});
                }
            }
        }
        const vgyro::BodeCurve d = vgyro::bode(vgyro::discreteDifferencingResponse(array), f);
        specs.push_back({QStringLiteral("differencing"), d.frequencyHz, d.magnitudeDb, d.phaseDeg,
                         PlotStyle::roleColor(SeriesRole::Differencing), true});

        vgyro::ui::BodePlot plot;
        plot.setTitle(QStringLiteral("Frequency response, common rate to fused estimate"));
        plot.setResponses(specs);
        plot.setBandwidthMarkers(markers);
        plot.resize(1000, 700);
        QCOMPARE(markers.size(), std::size_t{1});
        // At the marked bandwidth the strong curve is 3 dB below its DC value (nearest grid
        // point, 50 per decade).
        const vgyro::ui::BodeCurveSpec& strong = specs[2];
        const auto at = static_cast<std::size_t>(
            std::lower_bound(f.begin(), f.end(), markers[0].frequencyHz) - f.begin());
        QVERIFY(std::abs(strong.magnitudeDb[at] - strong.magnitudeDb[0] + 3.0) < 0.3);
        exportAndCheck(*plot.magnitudePlot(), QStringLiteral("bode.png"));
        exportAndCheck(*plot.phasePlot(), QStringLiteral("bode-phase.png"));
    }

    void allanOfAStaticRecording() {
        const vgyro::Scenario scenario = vgyro::scenario("static", 11);
        const vgyro::Recording recording = vgyro::simulateArray(scenario.spec);
        const double arwDegPerSqrtHour =
            vgyro::units::arwToDegPerSqrtHour(scenario.spec.array.gyro(0).arwDpsPerSqrtHz);

        std::vector<vgyro::ui::AllanChannel> channels;
        int colour = 0;
        for (vgyro::ChannelAllanCurve& c : vgyro::recordingAllanCurves(recording)) {
            const bool mean = c.label == vgyro::kMeanOfGyrosLabel;
            const QColor color = mean ? PlotStyle::roleColor(SeriesRole::MeanOfGyros)
                                      : PlotStyle::channelColor(colour++);
            vgyro::NoiseFit fit = vgyro::fitNoise(c.curve);
            channels.push_back({QString::fromStdString(c.label), std::move(c.curve), fit, color});
        }
        vgyro::DirectFilter direct(scenario.spec.array, 1e3);
        const Eigen::VectorXd fused = vgyro::runFilter(direct, recording);
        vgyro::AllanCurve fusedCurve = vgyro::overlappingAllanDeviation(fused, recording.fsHz);
        const vgyro::NoiseFit fusedFit = vgyro::fitNoise(fusedCurve);
        channels.push_back({QStringLiteral("direct q=1e3"), std::move(fusedCurve), fusedFit,
                            PlotStyle::roleColor(SeriesRole::Direct)});

        // Each gyro's fitted ARW is near the simulated one (1800 s of data: a few percent).
        for (int g = 0; g < recording.gyroCount(); ++g) {
            const auto& fit = channels[static_cast<std::size_t>(g)].fit;
            QVERIFY(fit.arw.has_value());
            QVERIFY2(std::abs(fit.arw->arwDegPerSqrtHour / arwDegPerSqrtHour - 1.0) < 0.1,
                     qPrintable(QString::number(fit.arw->arwDegPerSqrtHour)));
        }

        vgyro::ui::AllanPlot plot;
        plot.setTitle(QStringLiteral("Allan deviation, static recording"));
        plot.setChannels(channels);
        plot.resize(1000, 600);
        plot.replot();
        QCOMPARE(plot.channelCount(), recording.gyroCount() + 2);
        // The drawn ARW line of gyro1 reads its fitted N [deg/h] at tau = 1 s.
        const QwtPlotCurve* line = plot.fitLine(0, vgyro::ui::NoiseTerm::Arw);
        const QPointF a = line->sample(0);
        const double atOneSecond = a.y() * std::pow(1.0 / a.x(), -0.5);
        QVERIFY(std::abs(atOneSecond / (channels[0].fit.arw->arwDpsPerSqrtHz * 3600.0) - 1.0) <
                1e-12);
        exportAndCheck(plot, QStringLiteral("allan.png"));
        plot.setActiveChannel(recording.gyroCount() + 1); // the fused output's regions
        exportAndCheck(plot, QStringLiteral("allan-direct-active.png"));
    }
};

QTEST_MAIN(PlotsGalleryTest)
#include "plots_gallery_test.moc"
