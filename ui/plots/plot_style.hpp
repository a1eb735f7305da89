#pragma once
// The shared look of every vgyro plot: canvas, grid, fonts and the colours of channels and of
// the fixed roles (reference, models, mean), so a gyro or a model has the same colour in the
// time, Allan and Bode plots.

#include <QColor>

class QwtPlot;
class QwtPlotGrid;

namespace vgyro::ui {

// Curves that are not one of the gyros.
enum class SeriesRole { Reference, Direct, Differencing, Adaptive, MeanOfGyros };

struct PlotStyle {
    // Number of distinguishable channel colours; channelColor wraps around after that.
    static constexpr int channelPaletteSize = 16;
    // Colour of gyro channel `index` (0-based), none of them a role colour.
    static QColor channelColor(int index);
    static QColor roleColor(SeriesRole role);
    // `color` with the given opacity (0..255), for faint curves and shaded bands.
    static QColor withAlpha(const QColor& color, int alpha);

    static QColor canvasBackground();
    static QColor guideColor(); // guide lines (-3 dB) and axis-like markers

    // Canvas background and frame, a major/minor grid (returned, owned by the plot), and
    // auto-replot off (the plots replot explicitly, once per change).
    static QwtPlotGrid* apply(QwtPlot& plot);
};

} // namespace vgyro::ui
