#include "ui/plots/plot_style.hpp"

#include <QPen>
#include <array>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>

namespace vgyro::ui {

namespace {

// Tableau 10 without its red, blue and grey (kept for the roles), then darker and extra hues.
constexpr std::array<QRgb, PlotStyle::channelPaletteSize> channelPalette = {
    0xff7f0e, 0x2ca02c, 0x9467bd, 0x8c564b, 0xe377c2, 0xbcbd22, 0x17becf, 0x393b79,
    0x637939, 0x8c6d31, 0x843c39, 0x7b4173, 0x008080, 0xe7ba52, 0x6b6ecf, 0x3d3d3d};

} // namespace

QColor PlotStyle::channelColor(int index) {
    const int wrapped = ((index % channelPaletteSize) + channelPaletteSize) % channelPaletteSize;
    return QColor::fromRgb(channelPalette[static_cast<std::size_t>(wrapped)]);
}

QColor PlotStyle::roleColor(SeriesRole role) {
    switch (role) {
    case SeriesRole::Reference:
        return QColor::fromRgb(0x000000);
    case SeriesRole::Direct:
        return QColor::fromRgb(0xd62728);
    case SeriesRole::Differencing:
        return QColor::fromRgb(0x1f77b4);
    case SeriesRole::Adaptive:
        return QColor::fromRgb(0xc000c0); // magenta: far from the models' red and blue
    case SeriesRole::MeanOfGyros:
        return QColor::fromRgb(0x7f7f7f);
    }
    return QColor::fromRgb(0x000000);
}

QColor PlotStyle::withAlpha(const QColor& color, int alpha) {
    QColor result = color;
    result.setAlpha(alpha);
    return result;
}

QColor PlotStyle::canvasBackground() {
    return QColor::fromRgb(0xffffff);
}

QColor PlotStyle::guideColor() {
    return QColor::fromRgb(0x555555);
}

QwtPlotGrid* PlotStyle::apply(QwtPlot& plot) {
    plot.setAutoReplot(false);
    plot.setCanvasBackground(canvasBackground());
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot.canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setLineWidth(1);
    }
    auto* grid = new QwtPlotGrid();
    grid->enableXMin(true);
    grid->enableYMin(true);
    grid->setMajorPen(QColor::fromRgb(0xc8c8c8), 0.0, Qt::SolidLine);
    grid->setMinorPen(QColor::fromRgb(0xe6e6e6), 0.0, Qt::DotLine);
    grid->attach(&plot); // owned by the plot
    return grid;
}

} // namespace vgyro::ui
