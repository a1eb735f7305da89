#pragma once
// Export of a QwtPlot to a file: PNG, SVG or PDF, chosen by the file name's extension,
// rendered through QwtPlotRenderer at a physical size [mm] and resolution [dpi].
// The file is written to a temporary file beside the target and renamed over it only when
// complete, so a failed export never leaves a truncated file or destroys an older one.

#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>

class QwtPlot;

namespace vgyro::ui {

enum class PlotExportFormat { Png, Svg, Pdf };

struct PlotExportSettings {
    double widthMm = 160.0;  // document width [mm]
    double heightMm = 100.0; // document height [mm]
    int dpi = 150;           // resolution [dots per inch]: pixels of a PNG, units of SVG/PDF
};

// Thrown on an unknown extension, invalid settings or a failed write; what() names the file.
class PlotExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The format for a file name by its extension (case-insensitive), or nothing if unknown.
std::optional<PlotExportFormat> plotExportFormatFor(const QString& filePath);

// Lower-case extensions accepted by exportPlot: "png", "svg", "pdf".
QStringList plotExportSuffixes();

// A QFileDialog name filter for the accepted formats, e.g. "PNG image (*.png);;...".
QString plotExportFileFilter();

// The pixel size of a PNG export with these settings (rounded to whole pixels).
struct PixelSize {
    int width = 0;
    int height = 0;
};
PixelSize plotExportPixelSize(const PlotExportSettings& settings);

// Renders `plot` into `filePath`. Throws PlotExportError on an unknown extension, a size
// or resolution out of range (size 1..2000 mm, 1..2400 dpi, at most 20000 px a side), or
// when the file cannot be written; an existing file at filePath is then left unchanged.
// Call on the GUI thread (it paints the plot's widgets).
void exportPlot(QwtPlot& plot, const QString& filePath, const PlotExportSettings& settings = {});

} // namespace vgyro::ui
