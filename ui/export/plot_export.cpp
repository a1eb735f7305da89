#include "ui/export/plot_export.hpp"

#include "ui/plots/time_plot.hpp"

#include <QColor>
#include <QFileInfo>
#include <QImage>
#include <QImageWriter>
#include <QMarginsF>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRectF>
#include <QSaveFile>
#include <QSvgGenerator>
#include <cmath>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

namespace vgyro::ui {

namespace {

constexpr double mmPerInch = 25.4;
constexpr double minSizeMm = 1.0;
constexpr double maxSizeMm = 2000.0;
constexpr int minDpi = 1;
constexpr int maxDpi = 2400;
constexpr int maxPixelsPerSide = 20000;

[[noreturn]] void fail(const QString& filePath, const QString& reason) {
    throw PlotExportError(
        QStringLiteral("cannot export plot to \"%1\": %2").arg(filePath, reason).toStdString());
}

double mmToDots(double mm, int dpi) {
    return mm / mmPerInch * static_cast<double>(dpi);
}

void checkSettings(const QString& filePath, const PlotExportSettings& s) {
    const auto sizeOk = [](double mm) {
        return std::isfinite(mm) && mm >= minSizeMm && mm <= maxSizeMm;
    };
    if (!sizeOk(s.widthMm) || !sizeOk(s.heightMm)) {
        fail(filePath, QStringLiteral("size %1 x %2 mm is outside %3..%4 mm")
                           .arg(s.widthMm)
                           .arg(s.heightMm)
                           .arg(minSizeMm)
                           .arg(maxSizeMm));
    }
    if (s.dpi < minDpi || s.dpi > maxDpi) {
        fail(filePath, QStringLiteral("resolution %1 dpi is outside %2..%3 dpi")
                           .arg(s.dpi)
                           .arg(minDpi)
                           .arg(maxDpi));
    }
}

QString plotTitle(const QwtPlot& plot) {
    const QString title = plot.title().text();
    return title.isEmpty() ? QStringLiteral("vgyro plot") : title;
}

// A time plot stacked above another shows no time axis title on screen; the figure stands
// alone and has it while it is painted.
class StandAloneTimeAxis {
public:
    explicit StandAloneTimeAxis(QwtPlot& plot)
        : plot_(qobject_cast<TimePlot*>(&plot)) {
        if (plot_ && plot_->isTimeAxisTitleShown()) {
            plot_ = nullptr; // nothing to put back
        }
        if (plot_) {
            plot_->setTimeAxisTitleShown(true);
        }
    }
    ~StandAloneTimeAxis() {
        if (plot_) {
            plot_->setTimeAxisTitleShown(false);
        }
    }
    StandAloneTimeAxis(const StandAloneTimeAxis&) = delete;
    StandAloneTimeAxis& operator=(const StandAloneTimeAxis&) = delete;

private:
    TimePlot* plot_;
};

// Paints the plot into `device`; returns false when the painter cannot start on it.
bool renderTo(QwtPlot& plot, QPaintDevice& device, const QRectF& rect) {
    const StandAloneTimeAxis timeAxis(plot);
    QwtPlotRenderer renderer;
    // A document has its own (white) page: the widget's background and frames are screen
    // decoration, not part of the figure.
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    QPainter painter;
    if (!painter.begin(&device)) {
        return false;
    }
    renderer.render(&plot, &painter, rect);
    return painter.end();
}

void writePng(QwtPlot& plot, QSaveFile& file, const PlotExportSettings& s) {
    const PixelSize px = plotExportPixelSize(s);
    if (px.width > maxPixelsPerSide || px.height > maxPixelsPerSide) {
        fail(file.fileName(), QStringLiteral("%1 x %2 pixels exceed %3 pixels a side")
                                  .arg(px.width)
                                  .arg(px.height)
                                  .arg(maxPixelsPerSide));
    }
    QImage image(px.width, px.height, QImage::Format_ARGB32);
    if (image.isNull()) {
        fail(file.fileName(),
             QStringLiteral("not enough memory for a %1 x %2 image").arg(px.width).arg(px.height));
    }
    const int dotsPerMeter =
        static_cast<int>(std::lround(static_cast<double>(s.dpi) / mmPerInch * 1000.0));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    image.fill(QColor(Qt::white));
    if (!renderTo(plot, image, QRectF(0.0, 0.0, px.width, px.height))) {
        fail(file.fileName(), QStringLiteral("cannot paint into the image"));
    }
    QImageWriter writer(&file, "png");
    writer.setText(QStringLiteral("Title"), plotTitle(plot));
    writer.setText(QStringLiteral("Software"), QStringLiteral("vgyro"));
    if (!writer.write(image)) {
        fail(file.fileName(), writer.errorString());
    }
}

void writeSvg(QwtPlot& plot, QSaveFile& file, const PlotExportSettings& s) {
    const QRectF rect(0.0, 0.0, mmToDots(s.widthMm, s.dpi), mmToDots(s.heightMm, s.dpi));
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setTitle(plotTitle(plot));
    generator.setDescription(QStringLiteral("Exported by vgyro"));
    generator.setResolution(s.dpi);
    generator.setSize(rect.size().toSize());
    generator.setViewBox(rect);
    if (!renderTo(plot, generator, rect)) {
        fail(file.fileName(), QStringLiteral("cannot start the SVG generator"));
    }
}

void writePdf(QwtPlot& plot, QSaveFile& file, const PlotExportSettings& s) {
    const QRectF rect(0.0, 0.0, mmToDots(s.widthMm, s.dpi), mmToDots(s.heightMm, s.dpi));
    QPdfWriter writer(&file);
    writer.setTitle(plotTitle(plot));
    writer.setCreator(QStringLiteral("vgyro"));
    // ExactMatch: a size near a standard one (A5, ...) must not be snapped to it.
    writer.setPageSize(QPageSize(QSizeF(s.widthMm, s.heightMm), QPageSize::Millimeter, QString(),
                                 QPageSize::ExactMatch));
    writer.setPageMargins(QMarginsF(0.0, 0.0, 0.0, 0.0), QPageLayout::Millimeter);
    writer.setResolution(s.dpi);
    if (!renderTo(plot, writer, rect)) {
        fail(file.fileName(), QStringLiteral("cannot start the PDF writer"));
    }
}

} // namespace

std::optional<PlotExportFormat> plotExportFormatFor(const QString& filePath) {
    const QString suffix = QFileInfo(filePath).suffix().toLower();
    if (suffix == QLatin1String("png")) {
        return PlotExportFormat::Png;
    }
    if (suffix == QLatin1String("svg")) {
        return PlotExportFormat::Svg;
    }
    if (suffix == QLatin1String("pdf")) {
        return PlotExportFormat::Pdf;
    }
    return std::nullopt;
}

QStringList plotExportSuffixes() {
    return {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")};
}

QString plotExportFileFilter() {
    return QStringLiteral("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");
}

PixelSize plotExportPixelSize(const PlotExportSettings& settings) {
    return {static_cast<int>(std::lround(mmToDots(settings.widthMm, settings.dpi))),
            static_cast<int>(std::lround(mmToDots(settings.heightMm, settings.dpi)))};
}

void exportPlot(QwtPlot& plot, const QString& filePath, const PlotExportSettings& settings) {
    const std::optional<PlotExportFormat> format = plotExportFormatFor(filePath);
    if (!format) {
        fail(filePath, QStringLiteral("unknown file extension \"%1\" (use .png, .svg or .pdf)")
                           .arg(QFileInfo(filePath).suffix()));
    }
    checkSettings(filePath, settings);

    QSaveFile file(filePath);
    if (!file.open(QIODevice::WriteOnly)) {
        fail(filePath, file.errorString());
    }
    switch (*format) {
    case PlotExportFormat::Png:
        writePng(plot, file, settings);
        break;
    case PlotExportFormat::Svg:
        writeSvg(plot, file, settings);
        break;
    case PlotExportFormat::Pdf:
        writePdf(plot, file, settings);
        break;
    }
    // commit() fails if any write failed; the temporary file is then removed and an older
    // file at filePath stays as it was.
    if (!file.commit()) {
        fail(filePath, file.errorString());
    }
}

} // namespace vgyro::ui
