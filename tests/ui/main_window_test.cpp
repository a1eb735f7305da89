// The main window driven offscreen as a user would: open a sample file, move the q_omega
// slider (and back to a recent q_omega), open a bad file, export, save and reopen a session,
// switch the adaptive model.

#include "core/analysis/frequency_response.hpp"
#include "core/analysis/fused_allan.hpp"
#include "core/analysis/fusion_report.hpp"
#include "core/filters/adaptive_direct_filter.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/noise_header.hpp"
#include "core/io/text_format.hpp"
#include "core/model/units.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/allan_plot.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/series_data.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/session/session.hpp"
#include "ui/views/allan_view.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"

#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QPen>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>

using namespace vgyro;
using namespace vgyro::ui;

namespace {

const QString kSwingFile = QStringLiteral(VGYRO_SAMPLE_DATA_DIR "/table5-turntable-swing.csv");
constexpr int kTimeoutMs = 60000;

// The table column with this header.
int column(const TableModel& model, const QString& header) {
    for (int c = 0; c < model.columnCount(); ++c) {
        if (model.headerData(c, Qt::Horizontal).toString() == header) {
            return c;
        }
    }
    return -1;
}

QString cell(const TableModel& model, int row, const QString& header) {
    return model.data(model.index(row, column(model, header))).toString();
}

void waitForPicture(MainWindow& window) {
    QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() && !window.isBusy(), kTimeoutMs);
}

// The swing file's array as its header describes it (what the window's model panel holds).
GyroArrayModel swingArrayModel(double fsHz) {
    const auto noise = noiseFromHeader(readHeaderParameters(kSwingFile.toStdString()), 6).value();
    std::vector<GyroNoise> gyros;
    for (std::size_t i = 0; i < 6; ++i) {
        gyros.push_back({units::arwToDpsPerSqrtHz(noise.arwDegPerSqrtHour[i]),
                         units::rrwToDpsPerSqrtS(noise.rrwDegPerHourPerSqrtHour[i])});
    }
    return GyroArrayModel(gyros, fsHz);
}

// Moves the slider by `ticks` and waits for the new picture.
void stepSlider(MainWindow& window, int ticks) {
    auto* slider = window.filterPanel()->findChild<QSlider*>();
    QVERIFY(slider);
    const FusionResultPtr before = window.lastResult();
    slider->setValue(slider->value() + ticks);
    QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != before && !window.isBusy(), kTimeoutMs);
}

// Counts the layout requests a widget receives (what a changed title asks of a plot).
class LayoutRequestCounter : public QObject {
public:
    explicit LayoutRequestCounter(QObject* watched) { watched->installEventFilter(this); }
    int count = 0;

protected:
    bool eventFilter(QObject*, QEvent* event) override {
        count += event->type() == QEvent::LayoutRequest ? 1 : 0;
        return false;
    }
};

} // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void tableMatchesTheCoreFigures() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);

        // The core's own report for the same file, parameters from its header.
        const CsvReadResult csv = readCsvFile(kSwingFile.toStdString(), {});
        // The three models run here directly (the adaptive one is on by default).
        const GyroArrayModel array = swingArrayModel(csv.recording.fsHz);
        const double qOmega = window.filterPanel()->qOmega();
        DirectFilter direct(array, qOmega, {});
        DifferencingFilter differencing(array, {});
        AdaptiveDirectFilter adaptive(array, AdaptiveOptions{}, {});
        FusionReportBuilder builder(csv.recording, ReferenceSignal::recordingColumn(), {});
        builder.addDirect(qOmega, runFilter(direct, csv.recording),
                          directBandwidth(array, qOmega, {}));
        builder.addDifferencing(runFilter(differencing, csv.recording));
        builder.addAdaptive(runFilter(adaptive, csv.recording));
        const Table expected = fusionTable(builder.finish(array), "", {});
        const TableModel& model = *window.statisticsModel();
        QCOMPARE(model.rowCount(), static_cast<int>(expected.rows().size()));
        QCOMPARE(model.columnCount(), static_cast<int>(expected.columns().size()));
        // The GUI's digits: 4 significant digits for measured values (the exports keep the
        // column's 6 or 4), whole-number columns as the table writes them.
        for (int c = 0; c < model.columnCount(); ++c) {
            const auto column = static_cast<std::size_t>(c);
            bool whole = true;
            for (const auto& row : expected.rows()) {
                const double* v = std::get_if<double>(&row[column]);
                whole = whole && (v == nullptr || std::isnan(*v) || std::trunc(*v) == *v);
            }
            for (int r = 0; r < model.rowCount(); ++r) {
                const auto row = static_cast<std::size_t>(r);
                const double* v = std::get_if<double>(&expected.rows()[row][column]);
                const std::string text =
                    v == nullptr || std::isnan(*v) || whole
                        ? expected.displayText(row, column)
                        : significantNumberText(
                              *v, std::min(4, expected.columns()[column].significantDigits));
                QCOMPARE(model.data(model.index(r, c)).toString().toStdString(), text);
            }
            if (expected.isNumericColumn(column) && !whole) {
                QVERIFY(model.headerData(c, Qt::Horizontal, Qt::ToolTipRole)
                            .toString()
                            .startsWith(QStringLiteral("4 significant digits")));
            }
        }
        // One table, one precision: no measured number has more than 4 significant digits.
        const int sigma = column(model, QStringLiteral("1-sigma error [deg/s]"));
        const int mean = column(model, QStringLiteral("mean [deg/s]"));
        QVERIFY(sigma >= 0 && mean >= 0);
        QCOMPARE(model.data(model.index(0, mean)).toString().toStdString(),
                 significantNumberText(
                     std::get<double>(expected.rows()[0][static_cast<std::size_t>(mean)]), 4));
        QVERIFY(window.windowTitle().contains(QStringLiteral("table5-turntable-swing.csv")));
    }

    void theSliderMovesTheDirectRowAndTheBodeCurveOnly() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const TableModel& model = *window.statisticsModel();
        const QString sigma = QStringLiteral("1-sigma error [deg/s]");
        const QString directBefore = cell(model, 0, sigma);
        const QString differencingBefore = cell(model, 1, sigma);
        const FusionResultPtr before = window.lastResult();

        auto* slider = window.filterPanel()->findChild<QSlider*>();
        QVERIFY(slider);
        QSignalSpy changed(&model, &TableModel::dataChanged);
        QSignalSpy reset(&model, &TableModel::modelReset);
        slider->setValue(slider->value() - 2 * FilterPanel::kSliderStepsPerDecade); // q / 100
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != before && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.lastResult()->request.qOmega, before->request.qOmega / 100.0);
        QVERIFY(cell(model, 0, sigma) != directBefore);
        // Only the direct model depends on q_omega: the view is told about its row alone.
        QCOMPARE(reset.count(), 0);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.at(0).at(0).toModelIndex().row(), 0);
        QCOMPARE(changed.at(0).at(1).toModelIndex().row(), 0);
        QCOMPARE(cell(model, 1, sigma), differencingBefore);
        QCOMPARE(cell(model, 0, QStringLiteral("q_omega [deg/h]")),
                 QString::number(before->request.qOmega / 100.0, 'g', 3));
        // The strong Bode curve is the new q_omega's and its magnitude moved.
        const auto current = [](const FusionResult& r) {
            return std::find_if(r.bode.begin(), r.bode.end(),
                                [](const BodeSeries& s) { return s.current; });
        };
        QVERIFY(current(*window.lastResult())->curve.magnitudeDb !=
                current(*before)->curve.magnitudeDb);
        QVERIFY(window.bodePlot()->responseCount() > 1);
    }

    void aStepBackShowsTheRecentPictureWithoutFiltering() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const TableModel& model = *window.statisticsModel();
        const QString sigma = QStringLiteral("1-sigma error [deg/s]");
        const QString directBefore = cell(model, 0, sigma);
        const FusionResultPtr before = window.lastResult();
        auto* slider = window.filterPanel()->findChild<QSlider*>();
        QVERIFY(slider);
        const std::uint64_t runs = window.fusionRunCount();

        slider->setValue(slider->value() - 10);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != before && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.fusionRunCount(), runs + 1);
        const FusionResultPtr moved = window.lastResult();
        QVERIFY(cell(model, 0, sigma) != directBefore);

        slider->setValue(slider->value() + 10);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != moved && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.fusionRunCount(), runs + 1); // no filter ran for the step back
        QVERIFY(window.lastResult()->fromCache);
        QCOMPARE(window.lastResult()->request.qOmega, before->request.qOmega);
        QCOMPARE(cell(model, 0, sigma), directBefore);
        // The fused plot draws the series computed the first time.
        const QwtPlotCurve* direct =
            window.timeView()->fusedPlot()->curve(QStringLiteral("direct"));
        QVERIFY(direct);
        QCOMPARE(seriesViewOf(*direct)->y, before->directDps->data());
    }

    void stepsBackAndForthDrawTheErrorCurvesFromKeptImages() {
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.openFile(kSwingFile);
        waitForPicture(window);
        TimePlot& errors = *window.timeView()->errorPlot();
        const auto repaint = [&] { errors.canvas()->repaint(); };
        repaint();
        // Each result delivered is a new object, also from the cache, and so is each error
        // view's owner: the plot must still know the curves it drew (a drawing is kept as an
        // image when it comes again, and blended from the next time on).
        for (const int ticks : {10, -10, 10, -10}) {
            stepSlider(window, ticks);
            repaint();
        }
        QVERIFY(window.lastResult()->fromCache);
        for (const QString& title : {QStringLiteral("direct"), QStringLiteral("differencing")}) {
            QVERIFY2(errors.curveDrawnFromImage(title), qPrintable(title));
        }
    }

    void theBodeCurvesFollowMovesMadeWhileTheTabWasHidden() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        BodePlot& plot = *window.bodePlot();
        QVERIFY(!plot.isVisible()); // the Time tab is in view
        for (const int ticks : {10, 10, -35}) {
            stepSlider(window, ticks);
            QVERIFY(plot.hasPendingChanges()); // kept, not built, while nobody sees them
        }
        const GyroArrayModel array = swingArrayModel(window.source()->recording->fsHz);
        // The direct model's responses at q and two decades either side, strong at q, then
        // the differencing model's, computed here from the model for the shown frequencies.
        const auto checkCurves = [&] {
            const double q = window.filterPanel()->qOmega();
            QCOMPARE(plot.responseCount(), 6);
            for (int i = 0; i < 5; ++i) {
                const double qi = q * std::pow(10.0, i - 2);
                const QwtPlotCurve& magnitude = *plot.magnitudeCurve(i);
                const QwtPlotCurve& phase = *plot.phaseCurve(i);
                QVERIFY2(magnitude.title().text().startsWith(QStringLiteral("direct q_omega=")),
                         qPrintable(magnitude.title().text()));
                QCOMPARE(magnitude.title().text().mid(15).toDouble(),
                         QString::number(qi, 'g', 4).toDouble());
                QCOMPARE(magnitude.pen().widthF(), i == 2 ? 2.0 : 1.0); // strong at q only
                std::vector<double> frequencyHz;
                const int points = static_cast<int>(magnitude.dataSize());
                for (int k = 0; k < points; ++k) {
                    frequencyHz.push_back(magnitude.sample(k).x());
                }
                QVERIFY(frequencyHz.size() > 100);
                const DiscreteResponse response = discreteDirectResponse(array, qi, {});
                const BodeCurve expected = vgyro::bode(response, frequencyHz);
                for (int k = 0; k < points; ++k) {
                    const auto at = static_cast<std::size_t>(k);
                    QVERIFY(std::abs(magnitude.sample(k).y() - expected.magnitudeDb[at]) < 1e-9);
                    QVERIFY(std::abs(phase.sample(k).y() - expected.phaseDeg[at]) < 1e-9);
                }
                if (i == 2) {
                    QCOMPARE(plot.bandwidthMarkers().size(), std::size_t{1});
                    QCOMPARE(plot.bandwidthMarkers()[0]->xValue(), bandwidthHz(response).value());
                }
            }
            QCOMPARE(plot.magnitudeCurve(5)->title().text(), QStringLiteral("differencing"));
        };
        window.showTab(QStringLiteral("bode"));
        QVERIFY(plot.isVisible());
        QVERIFY(!plot.hasPendingChanges()); // built when shown
        checkCurves();
        if (QTest::currentTestFailed()) {
            return;
        }
        // In view, a move rebuilds them at once.
        stepSlider(window, 50);
        QVERIFY(!plot.hasPendingChanges());
        checkCurves();
    }

    void theFusedPlotShowsTheSlidersQOmega() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        TimePlot& fused = *window.timeView()->fusedPlot();
        const LayoutRequestCounter layouts(&fused);
        // Up, down, back to the first q_omega (a recent result) and a decade up.
        for (const int ticks : {10, -9, -1, 100}) {
            stepSlider(window, ticks);
            const double q = window.filterPanel()->qOmega();
            const QString note = fused.canvasNote();
            QVERIFY(fused.isCanvasNoteShown());
            const QRegularExpressionMatch match =
                QRegularExpression(QStringLiteral("^direct: q_omega = (\\S+) deg/h$")).match(note);
            QVERIFY2(match.hasMatch(), qPrintable(note));
            QVERIFY2(std::abs(match.captured(1).toDouble() / q - 1.0) < 5e-4, qPrintable(note));
            QCOMPARE(fused.title().text(), QStringLiteral("Fused rates [deg/s]"));
            QCoreApplication::processEvents(); // a posted layout request would arrive now
        }
        QVERIFY(window.lastResult()->request.qOmega == window.filterPanel()->qOmega());
        // The note changes no size: the plot was not laid out again.
        QCOMPARE(layouts.count, 0);
    }

    void keysStepQOmegaByDecades() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.openFile(kSwingFile);
        waitForPicture(window);
        const FusionResultPtr before = window.lastResult();
        QTest::keyClick(&window, Qt::Key_Up, Qt::ControlModifier);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != before && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.lastResult()->request.qOmega, 10.0 * before->request.qOmega);
        const FusionResultPtr up = window.lastResult();
        QTest::keyClick(&window, Qt::Key_Down, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != up && !window.isBusy(), kTimeoutMs);
        QCOMPARE(window.lastResult()->request.qOmega,
                 10.0 * before->request.qOmega * std::pow(10.0, -0.1));
    }

    void aBadFileShowsTheErrorAndKeepsTheData() {
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("time_s,g1,g2\n0,1,2\n0.01,1,oops\n");
        file.close();

        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const auto recording = window.source()->recording;
        QSignalSpy failures(&window, &MainWindow::loadFailed);
        window.openFile(bad);
        QTRY_COMPARE_WITH_TIMEOUT(failures.count(), 1, kTimeoutMs);
        const QString message = failures.takeFirst().at(0).toString();
        QVERIFY2(message.contains(bad + QStringLiteral(":3:")), qPrintable(message));
        const auto boxes = window.findChildren<QMessageBox*>();
        QCOMPARE(boxes.size(), 1);
        QVERIFY(boxes.front()->text().contains(QStringLiteral("oops")) ||
                boxes.front()->text().contains(bad));
        QVERIFY(window.source()->recording == recording);
        QVERIFY(window.statisticsModel()->rowCount() > 0);
    }

    void theReportHoldsFilesThatParse() {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        QTemporaryDir dir;
        window.writeReport(dir.path());

        for (const QString& name :
             {QStringLiteral("raw"), QStringLiteral("fused"), QStringLiteral("errors"),
              QStringLiteral("adaptive_q_omega"), QStringLiteral("bode")}) {
            const QImage png(dir.filePath(name + QStringLiteral(".png")));
            QVERIFY2(!png.isNull() && png.width() > 500, qPrintable(name));
            QFile svg(dir.filePath(name + QStringLiteral(".svg")));
            QVERIFY(svg.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&svg);
            int paths = 0;
            while (!xml.atEnd()) {
                if (xml.readNext() == QXmlStreamReader::StartElement &&
                    xml.name() == QLatin1String("path")) {
                    ++paths;
                }
            }
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY(paths > 0);
        }
        QFile fused(dir.filePath(QStringLiteral("fused.csv")));
        QVERIFY(fused.open(QIODevice::ReadOnly));
        QByteArray line;
        int dataLines = 0;
        QByteArray header;
        while (!(line = fused.readLine()).isEmpty()) {
            if (line.startsWith('#')) {
                continue;
            }
            header.isEmpty() ? void(header = line.trimmed()) : void(++dataLines);
        }
        QCOMPARE(header, QByteArray("time_s,reference_dps,direct_dps,differencing_dps,"
                                    "adaptive_dps,adaptive_q_omega_deg_h,mean_of_gyros_dps,"
                                    "direct_error_dps,differencing_error_dps,adaptive_error_dps"));
        QCOMPARE(dataLines, static_cast<int>(window.source()->recording->sampleCount()));
        QFile index(dir.filePath(QStringLiteral("index.md")));
        QVERIFY(index.open(QIODevice::ReadOnly));
        const QByteArray markdown = index.readAll();
        QVERIFY(markdown.contains("![bode](bode.png)"));
        QVERIFY(markdown.contains("| direct"));
        QFile statistics(dir.filePath(QStringLiteral("statistics.csv")));
        QVERIFY(statistics.open(QIODevice::ReadOnly));
        QVERIFY(statistics.readAll().contains("model,q_omega [deg/h],mean [deg/s]"));
    }

    void theFusedCsvIsTheCommandLinesByteForByte() {
        // One pipeline: the GUI's export and `vgyro-cli fuse -o` of the same file and options
        // differ in the line that says when they were written, nothing else.
        QTemporaryDir dir;
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        window.filterPanel()->stepDecades(-1.0); // not the default q_omega
        const double qOmega = window.filterPanel()->qOmega();
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult()->request.qOmega == qOmega && !window.isBusy(),
                                 kTimeoutMs);
        window.writeReport(dir.path());
        QProcess cli;
        cli.start(QStringLiteral(VGYRO_CLI_PATH),
                  {QStringLiteral("fuse"), kSwingFile, QStringLiteral("--q"),
                   QString::number(qOmega, 'g', 17), QStringLiteral("--adaptive"),
                   QStringLiteral("-o"), dir.filePath(QStringLiteral("cli.csv"))});
        QVERIFY(cli.waitForFinished(kTimeoutMs));
        QCOMPARE(cli.exitCode(), 0);
        const auto lines = [](const QString& path) {
            QFile file(path);
            return file.open(QIODevice::ReadOnly) ? file.readAll().split('\n')
                                                  : QList<QByteArray>();
        };
        QList<QByteArray> gui = lines(dir.filePath(QStringLiteral("fused.csv")));
        QList<QByteArray> command = lines(dir.filePath(QStringLiteral("cli.csv")));
        QVERIFY(gui.size() > 1000);
        QVERIFY(gui.front().startsWith("# vgyro fused rates [deg/s], written "));
        QVERIFY(gui.contains("time_s,reference_dps,direct_dps,differencing_dps,adaptive_dps,"
                             "adaptive_q_omega_deg_h,mean_of_gyros_dps,direct_error_dps,"
                             "differencing_error_dps,adaptive_error_dps"));
        QVERIFY(command.front().startsWith("# vgyro fused rates [deg/s], written "));
        gui.removeFirst();
        command.removeFirst();
        QCOMPARE(gui.size(), command.size());
        for (qsizetype i = 0; i < gui.size(); ++i) {
            QCOMPARE(gui[i], command[i]);
        }
    }

    void aSessionReopensWithTheSameParameters() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("s.vgyro.json"));
        {
            MainWindow window;
            window.show();
            window.openFile(kSwingFile);
            waitForPicture(window);
            window.filterPanel()->setQOmega(12345.0);
            window.referencePanel()->setValues({2.5, 60.0, 0.25, 10.0, 0.0, 0.02, 5.0});
            window.referencePanel()->setMode(ReferencePanel::Mode::Constant);
            window.saveSession(path);
        }
        MainWindow reopened;
        reopened.show();
        reopened.openSession(path);
        waitForPicture(reopened);
        QCOMPARE(reopened.filterPanel()->qOmega(), 12345.0);
        QCOMPARE(reopened.lastResult()->request.qOmega, 12345.0);
        QCOMPARE(reopened.referencePanel()->mode(), ReferencePanel::Mode::Constant);
        QCOMPARE(reopened.referencePanel()->values().constantDps, 2.5);
        QCOMPARE(reopened.referencePanel()->values().fitMaxHz, 5.0);
        const auto* constant =
            std::get_if<ReferenceSignal::Constant>(&reopened.lastResult()->resolvedReference.kind);
        QVERIFY(constant && constant->valueDps == 2.5);
        QCOMPARE(reopened.source()->origin.filePath, kSwingFile);
    }

    void theAdaptiveModelShowsEverywhereAndSwitchesOff() {
        MainWindow window;
        window.show();
        window.openFile(kSwingFile);
        waitForPicture(window);
        const TimeSeriesView& time = *window.timeView();
        const FusionResultPtr on = window.lastResult();
        QVERIFY(on->adaptiveDps && on->adaptiveQOmegaDegH);
        QVERIFY(time.fusedPlot()->curveTitles().contains(QStringLiteral("adaptive")));
        QVERIFY(time.errorPlot()->curveTitles().contains(QStringLiteral("adaptive")));
        // The q_omega plot: the effective q_omega per sample, on a log axis.
        TimePlot& qOmega = *time.qOmegaPlot();
        QCOMPARE(qOmega.curveTitles(), QStringList{QStringLiteral("adaptive")});
        QVERIFY(dynamic_cast<const QwtLogScaleEngine*>(qOmega.axisScaleEngine(QwtAxis::YLeft)));
        // Its unit in its title, and on the axis where the axis is long enough to show it.
        QVERIFY(qOmega.title().text().contains(QStringLiteral("[deg/h]")));
        const QString axisTitle = qOmega.axisTitle(QwtAxis::YLeft).text();
        QVERIFY2(axisTitle.isEmpty() || axisTitle.contains(QStringLiteral("deg/h")),
                 qPrintable(axisTitle));
        const QwtPlotCurve* curve = qOmega.curve(QStringLiteral("adaptive"));
        QVERIFY(curve && curve->dataSize() > 0);
        QVERIFY(!qOmega.isShowingEmptyText());
        // It shares the time axis with the other plots.
        QCOMPARE(qOmega.visibleTimeRange().t1S, time.rawPlot()->visibleTimeRange().t1S);
        const TableModel& model = *window.statisticsModel();
        int row = -1;
        for (int r = 0; r < model.rowCount(); ++r) {
            row = cell(model, r, QStringLiteral("model")) == QLatin1String("adaptive") ? r : row;
        }
        QVERIFY(row >= 0);
        QCOMPARE(cell(model, row, QStringLiteral("bandwidth [Hz]")),
                 QStringLiteral("n/a")); // not a linear filter

        // Off: no run of the other models' again, and every trace of it gone.
        window.filterPanel()->adaptiveModel()->setChecked(false);
        QTRY_VERIFY_WITH_TIMEOUT(window.lastResult() != on && !window.isBusy(), kTimeoutMs);
        const FusionResultPtr off = window.lastResult();
        QVERIFY(!off->adaptiveDps && !off->request.adaptive);
        QVERIFY(off->directDps == on->directDps);
        QVERIFY(!time.fusedPlot()->curveTitles().contains(QStringLiteral("adaptive")));
        QVERIFY(qOmega.curveTitles().isEmpty());
        QVERIFY(qOmega.isShowingEmptyText());
        QCOMPARE(model.rowCount(), static_cast<int>(on->report.rows.size()) - 1);
    }

    void aSessionStoresTheAdaptiveModel() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("adaptive.vgyro.json"));
        const AdaptiveOptions options{1.0, 1e7, 3, 0.05};
        {
            MainWindow window;
            window.show();
            window.openFile(kSwingFile);
            waitForPicture(window);
            window.filterPanel()->adaptiveModel()->setChoice(false, options);
            window.saveSession(path);
        }
        MainWindow reopened;
        reopened.show();
        reopened.openSession(path);
        waitForPicture(reopened);
        const AdaptiveModelBox& box = *reopened.filterPanel()->adaptiveModel();
        QVERIFY(!box.enabled());
        QVERIFY(box.options() == options);
        QVERIFY(!reopened.lastResult()->request.adaptive);

        // On, with the same options: the request carries them.
        reopened.filterPanel()->adaptiveModel()->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(reopened.lastResult()->request.adaptive && !reopened.isBusy(),
                                 kTimeoutMs);
        QVERIFY(*reopened.lastResult()->request.adaptive == options);

        // A session written before the model (no "adaptive" field) still opens, without it.
        Session session = sessionFromJson(sessionToJson(reopened.session(), dir.path()),
                                          QStringLiteral("s.json"), dir.path());
        QVERIFY(session.adaptive && session.adaptive->enabled &&
                session.adaptive->options == options);
        QJsonObject old = QJsonDocument::fromJson(sessionToJson(session, dir.path())).object();
        old.remove(QStringLiteral("adaptive"));
        session =
            sessionFromJson(QJsonDocument(old).toJson(), QStringLiteral("old.json"), dir.path());
        QVERIFY(!session.adaptive);
        // A bad field is named.
        QJsonObject bad =
            QJsonDocument::fromJson(sessionToJson(reopened.session(), dir.path())).object();
        QJsonObject adaptive = bad.value(QStringLiteral("adaptive")).toObject();
        adaptive[QStringLiteral("models_per_decade")] = 2.5;
        bad[QStringLiteral("adaptive")] = adaptive;
        try {
            sessionFromJson(QJsonDocument(bad).toJson(), QStringLiteral("bad.json"), dir.path());
            QFAIL("a fractional models_per_decade was accepted");
        } catch (const JsonFieldError& error) {
            QVERIFY(QString::fromUtf8(error.what())
                        .contains(QStringLiteral("bad.json: field 'adaptive.models_per_decade'")));
        }
    }

    void aBrokenSessionNamesTheField() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            "{\"format\": \"vgyro-session\", \"version\": 1, \"source\": {\"kind\": \"tape\"}}");
        file.close();
        MainWindow window;
        QSignalSpy failures(&window, &MainWindow::loadFailed);
        window.openSession(path);
        QCOMPARE(failures.count(), 1);
        QVERIFY2(failures.front().at(0).toString().contains(QStringLiteral("'source.kind'")),
                 qPrintable(failures.front().at(0).toString()));
    }

    void theAllanFitFeedsTheArrayModel() {
        MainWindow window;
        window.show();
        window.simulate(QStringLiteral("static"), 5);
        waitForPicture(window);
        // Start from a wrong model: the fit must bring the simulator's ARW back.
        const int n = window.source()->recording->gyroCount();
        window.arrayPanel()->setNoise(std::vector<double>(static_cast<std::size_t>(n), 1.0),
                                      std::vector<double>(static_cast<std::size_t>(n), 100.0),
                                      std::nullopt);
        waitForPicture(window);
        QSignalSpy computed(window.allanView(), &AllanView::computed);
        QVERIFY(window.showTab(QStringLiteral("allan")));
        QTRY_COMPARE_WITH_TIMEOUT(computed.count(), 1, kTimeoutMs);
        // Every gyro, their mean and both fused outputs.
        QCOMPARE(window.allanView()->plot()->channelCount(), n + 3);
        // Bias instability: min ADEV / 0.664 where the curve has an inner minimum, else a
        // note whose tool tip says at which end the lowest point lies.
        const auto* table = window.allanView()->findChild<QTableWidget*>();
        QVERIFY(table);
        const auto& curves = window.allanView()->outcome().curves;
        QCOMPARE(table->rowCount(), static_cast<int>(curves.size()));
        for (int row = 0; row < table->rowCount(); ++row) {
            const std::vector<double>& adev = curves[static_cast<std::size_t>(row)].curve.adevDps;
            const auto lowest = std::min_element(adev.begin(), adev.end());
            const QTableWidgetItem* cell = table->item(row, AllanView::kBiasInstabilityColumn);
            if (lowest == adev.begin() || lowest == adev.end() - 1) {
                QCOMPARE(cell->text(), QString::fromLatin1(AllanView::kNoFlatRegion));
                QVERIFY2(cell->toolTip().contains(lowest == adev.begin()
                                                      ? QStringLiteral("shortest tau")
                                                      : QStringLiteral("longest tau")),
                         qPrintable(cell->toolTip()));
            } else {
                QCOMPARE(cell->text(), QString::number(*lowest / 0.664 * 3600.0, 'g', 4));
            }
        }
        for (QPushButton* button : window.allanView()->findChildren<QPushButton*>()) {
            if (button->text().startsWith(QStringLiteral("Apply"))) {
                button->click();
            }
        }
        const ArrayParameters applied = window.arrayPanel()->parameters();
        for (const double arw : applied.arwDegPerSqrtHour) {
            QVERIFY2(std::abs(arw - 6.2) < 0.1 * 6.2, qPrintable(QString::number(arw)));
        }
    }

    void theAllanChannelCurvesStartAtLoadAndStayAcrossQOmega() {
        MainWindow window;
        window.show();
        QVERIFY(window.showTab(QStringLiteral("allan")));
        bool computingAtLoad = false;
        connect(&window, &MainWindow::sourceLoaded, this,
                [&] { computingAtLoad = window.allanView()->isComputing(); });
        QSignalSpy computed(window.allanView(), &AllanView::computed);
        window.simulate(QStringLiteral("static"), 7);
        waitForPicture(window);
        QTRY_COMPARE_WITH_TIMEOUT(computed.count(), 1, kTimeoutMs);
        // Started when the data came, before the filters' first result.
        QVERIFY(computingAtLoad);
        const std::shared_ptr<const Recording> recording = window.source()->recording;
        const auto n = static_cast<std::size_t>(recording->gyroCount());
        const auto expectCurves = [&](const FusionResult& result) {
            std::vector<ChannelAllanCurve> expected = recordingAllanCurves(*recording);
            appendFusedAllanCurves(expected, *result.directDps, *result.differencingDps,
                                   recording->fsHz);
            const std::vector<ChannelAllanCurve>& curves = window.allanView()->outcome().curves;
            QCOMPARE(curves.size(), n + 3);
            for (std::size_t i = 0; i < curves.size(); ++i) {
                QCOMPARE(curves[i].label, expected[i].label);
                QCOMPARE(curves[i].curve.tauS, expected[i].curve.tauS);
                QCOMPARE(curves[i].curve.adevDps, expected[i].curve.adevDps);
            }
        };
        expectCurves(*window.lastResult());
        const std::shared_ptr<const AllanChannels> channels = window.allanView()->channels();
        QVERIFY(channels && channels->recording.lock() == recording);
        const std::vector<double> directBefore =
            window.allanView()->outcome().curves[n + 1].curve.adevDps;
        // A new q_omega: the same channel run, new fused curves.
        window.filterPanel()->chooseQOmega(window.lastResult()->request.qOmega * 10.0);
        QTRY_COMPARE_WITH_TIMEOUT(computed.count(), 2, kTimeoutMs);
        QCOMPARE(window.allanView()->channels().get(), channels.get());
        expectCurves(*window.lastResult());
        QVERIFY(window.allanView()->outcome().curves[n + 1].curve.adevDps != directBefore);
    }

    void aPresetSimulatesAndShows() {
        MainWindow window;
        window.show();
        window.simulate(QStringLiteral("table2-constant"), 3);
        waitForPicture(window);
        QCOMPARE(window.source()->recording->gyroCount(), 6);
        QVERIFY(window.source()->recording->referenceDps.has_value());
        QCOMPARE(window.source()->origin.kind, SourceOrigin::Kind::Simulation);
    }

    void theLastFilterOptionsAndQOmegaComeBack() {
        FilterOptions options;
        options.initialState = InitialStateMode::Zero;
        options.initialBiasVarianceDps2 = 0.25;
        options.initialRateVarianceDps2 = 400.0;
        {
            MainWindow window;
            window.show();
            window.arrayPanel()->setFilterOptions(options);
            window.filterPanel()->setQOmega(3e5);
            window.close(); // closing writes the settings
        }
        const MainWindow reopened;
        const FilterOptions back = reopened.arrayPanel()->filterOptions();
        QCOMPARE(back.initialState, InitialStateMode::Zero);
        QCOMPARE(back.initialBiasVarianceDps2, 0.25);
        QCOMPARE(back.initialRateVarianceDps2, 400.0);
        QCOMPARE(reopened.filterPanel()->qOmega(), 3e5);
        QSettings().clear(); // the other tests start from the defaults
    }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
