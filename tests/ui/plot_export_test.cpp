// Export of a QwtPlot to PNG, SVG and PDF through QwtPlotRenderer, headless.

#include "ui/export/export_settings_dialog.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/plots/time_plot.hpp"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QPainterPath>
#include <QPolygonF>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_shapeitem.h>
#include <qwt_text.h>

namespace {

constexpr int curvePoints = 201;

// A plot as the rate plots will be: title, axis titles, one curve of 201 points, and a
// shaded span (a QwtPlotShapeItem, drawn as a painter path).
std::unique_ptr<QwtPlot> makePlot() {
    auto plot = std::make_unique<QwtPlot>(QwtText(QStringLiteral("Fused rate")));
    plot->setAxisTitle(QwtPlot::xBottom, QStringLiteral("time [s]"));
    plot->setAxisTitle(QwtPlot::yLeft, QStringLiteral("rate [deg/s]"));
    QPolygonF points;
    for (int i = 0; i < curvePoints; ++i) {
        const double t = 0.01 * i;
        points << QPointF(t, 10.0 * std::sin(2.0 * std::numbers::pi * t));
    }
    auto* curve = new QwtPlotCurve(QStringLiteral("fused"));
    curve->setPen(QColor(Qt::blue), 2.0);
    curve->setSamples(points);
    curve->attach(plot.get()); // the plot owns its items
    auto* span = new QwtPlotShapeItem(QStringLiteral("swing"));
    QPainterPath spanPath;
    spanPath.addRect(QRectF(0.5, -5.0, 0.5, 10.0));
    span->setShape(spanPath);
    span->setBrush(QColor(255, 200, 0, 80));
    span->attach(plot.get());
    plot->resize(600, 400);
    plot->replot();
    return plot;
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    return file.readAll();
}

// True if the file at `path` (an earlier export) is unchanged and no temporary file was left.
bool onlyFileIs(const QTemporaryDir& dir, const QString& name) {
    const QStringList entries = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden);
    return entries == QStringList{name};
}

} // namespace

class PlotExportTest : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void formatIsChosenByExtension() {
        using vgyro::ui::PlotExportFormat;
        using vgyro::ui::plotExportFormatFor;
        QCOMPARE(plotExportFormatFor(QStringLiteral("a/b/plot.png")), PlotExportFormat::Png);
        QCOMPARE(plotExportFormatFor(QStringLiteral("plot.SVG")), PlotExportFormat::Svg);
        QCOMPARE(plotExportFormatFor(QStringLiteral("x.y.Pdf")), PlotExportFormat::Pdf);
        QVERIFY(!plotExportFormatFor(QStringLiteral("plot.bmp")));
        QVERIFY(!plotExportFormatFor(QStringLiteral("plot")));
        QCOMPARE(
            vgyro::ui::plotExportSuffixes(),
            (QStringList{QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")}));
    }

    void pngHasRequestedPixelSize() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("plot.png"));
        // 100 mm x 50 mm at 127 dpi = 500 x 250 pixels.
        vgyro::ui::exportPlot(*plot, path, {100.0, 50.0, 127});

        QImage image;
        QVERIFY(image.load(path, "PNG"));
        QCOMPARE(image.size(), QSize(500, 250));
        QCOMPARE(image.dotsPerMeterX(), 5000); // 127 dpi
        // Something was drawn: the page is white, the curve blue.
        int bluish = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                if (c.blue() > 150 && c.red() < 100 && c.green() < 100) {
                    ++bluish;
                }
            }
        }
        QVERIFY2(bluish > 200, qPrintable(QStringLiteral("%1 blue pixels").arg(bluish)));
        QVERIFY(onlyFileIs(dir, QStringLiteral("plot.png")));
    }

    void svgIsXmlWithPaths() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("plot.svg"));
        vgyro::ui::exportPlot(*plot, path, {120.0, 80.0, 96});

        const QByteArray svg = readAll(path);
        QVERIFY(!svg.isEmpty());
        QXmlStreamReader xml(svg);
        bool svgRoot = false;
        int paths = 0;
        qsizetype longestPolyline = 0;
        while (!xml.atEnd()) {
            if (xml.readNext() != QXmlStreamReader::StartElement) {
                continue;
            }
            if (xml.name() == QLatin1String("svg")) {
                svgRoot = true;
            } else if (xml.name() == QLatin1String("path")) {
                ++paths;
            } else if (xml.name() == QLatin1String("polyline")) {
                const QString points = xml.attributes().value(QLatin1String("points")).toString();
                longestPolyline = std::max(
                    longestPolyline,
                    points.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts)
                        .size());
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(svgRoot);
        QVERIFY2(paths > 0, "no <path> element (the shaded span) in the SVG");
        // The curve is vector data, all its points, not an embedded bitmap.
        QCOMPARE(longestPolyline, qsizetype{curvePoints});
        QVERIFY(svg.contains("Fused rate")); // the title travels along
    }

    void aStackedTimePlotsFigureHasItsTimeAxisTitle() {
        // On screen the time plot leaves its time axis title to the plot below; the figure
        // stands alone and has "time [s]", and the window keeps its compact look after.
        vgyro::ui::TimePlot plot(QStringLiteral("rate"), QStringLiteral("deg/s"));
        plot.setTitle(QStringLiteral("Raw gyro channels"));
        plot.setTimeAxisTitleShown(false);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("raw.svg"));
        vgyro::ui::exportPlot(plot, path, {120.0, 80.0, 96});
        QVERIFY(readAll(path).contains("time [s]"));
        QVERIFY(!plot.isTimeAxisTitleShown());
        // A plot that shows the title keeps it.
        plot.setTimeAxisTitleShown(true);
        vgyro::ui::exportPlot(plot, path, {120.0, 80.0, 96});
        QVERIFY(readAll(path).contains("time [s]"));
        QVERIFY(plot.isTimeAxisTitleShown());
    }

    void pdfIsPdf() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("plot.pdf"));
        vgyro::ui::exportPlot(*plot, path, {160.0, 100.0, 300});

        const QByteArray pdf = readAll(path);
        QVERIFY(pdf.startsWith("%PDF"));
        QVERIFY(pdf.trimmed().endsWith("%%EOF"));
        // The page is 160 x 100 mm = 453.5 x 283.5 pt (Qt rounds page sizes to whole points).
        const QRegularExpressionMatch box =
            QRegularExpression(QStringLiteral("/MediaBox \\[0 0 ([0-9.]+) ([0-9.]+)\\]"))
                .match(QString::fromLatin1(pdf));
        QVERIFY2(box.hasMatch(), "no /MediaBox in the PDF");
        QVERIFY(std::abs(box.captured(1).toDouble() - 160.0 / 25.4 * 72.0) <= 1.0);
        QVERIFY(std::abs(box.captured(2).toDouble() - 100.0 / 25.4 * 72.0) <= 1.0);
    }

    void unknownExtensionFailsAndWritesNothing() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("plot.bmp"));
        try {
            vgyro::ui::exportPlot(*plot, path);
            QFAIL("exportPlot accepted a .bmp file name");
        } catch (const vgyro::ui::PlotExportError& e) {
            const QString what = QString::fromUtf8(e.what());
            QVERIFY2(what.contains(QStringLiteral("unknown file extension")), e.what());
            QVERIFY2(what.contains(path), e.what());
        }
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    void failedExportKeepsTheOldFile() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("plot.png"));
        {
            QFile old(path);
            QVERIFY(old.open(QIODevice::WriteOnly));
            old.write("old contents");
        }
        // A size that cannot be rendered: nothing is written, the old file stays.
        QVERIFY_THROWS_EXCEPTION(vgyro::ui::PlotExportError,
                                 vgyro::ui::exportPlot(*plot, path, {0.0, 50.0, 96}));
        QVERIFY_THROWS_EXCEPTION(vgyro::ui::PlotExportError,
                                 vgyro::ui::exportPlot(*plot, path, {2000.0, 2000.0, 2400}));
        QCOMPARE(readAll(path), QByteArray("old contents"));
        QVERIFY(onlyFileIs(dir, QStringLiteral("plot.png")));

        // A successful export replaces it.
        vgyro::ui::exportPlot(*plot, path, {50.0, 50.0, 96});
        QVERIFY(readAll(path).startsWith("\x89PNG"));
        QVERIFY(onlyFileIs(dir, QStringLiteral("plot.png")));
    }

    void unwritableDirectoryFails() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto plot = makePlot();
        const QString path = dir.filePath(QStringLiteral("no/such/folder/plot.pdf"));
        QVERIFY_THROWS_EXCEPTION(vgyro::ui::PlotExportError, vgyro::ui::exportPlot(*plot, path));
        QVERIFY(!QFileInfo::exists(path));
    }

    void theSizeDialogShowsThePngSizeAndRemembersTheChoice() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        vgyro::ui::ExportSettingsDialog dialog;
        dialog.setSettings({254.0, 127.0, 100});
        // 254 mm is 10 inches: 1000 px at 100 dpi; 127 mm is 500 px.
        const auto labels = dialog.findChildren<QLabel*>();
        QVERIFY(std::any_of(labels.begin(), labels.end(), [](const QLabel* label) {
            return label->text() == QStringLiteral("1000 x 500 px");
        }));
        QCOMPARE(dialog.settings().dpi, 100);
        QCOMPARE(vgyro::ui::ExportSettingsDialog::remembered().widthMm,
                 vgyro::ui::PlotExportSettings{}.widthMm);
    }
};

QTEST_MAIN(PlotExportTest)
#include "plot_export_test.moc"
