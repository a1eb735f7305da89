#include "ui/plots/canvas_aligner.hpp"

#include <QTimer>
#include <algorithm>
#include <qwt_abstract_legend.h>
#include <qwt_plot.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>

namespace vgyro::ui {

CanvasAligner::CanvasAligner(QObject* parent)
    : QObject(parent) {}

void CanvasAligner::addPlot(QwtPlot* plot) {
    if (plot == nullptr || std::find(plots_.begin(), plots_.end(), plot) != plots_.end()) {
        return;
    }
    plots_.emplace_back(plot);
    for (const QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::XBottom)}) {
        connect(plot->axisWidget(axis), &QwtScaleWidget::scaleDivChanged, this,
                &CanvasAligner::scheduleAlign);
    }
    connect(plot, &QwtPlot::legendDataChanged, this, &CanvasAligner::scheduleAlign);
    connect(plot, &QObject::destroyed, this, [this] {
        std::erase_if(plots_, [](const QPointer<QwtPlot>& p) { return p.isNull(); });
    });
    scheduleAlign();
}

void CanvasAligner::scheduleAlign() {
    if (!scheduled_) {
        scheduled_ = true;
        QTimer::singleShot(0, this, &CanvasAligner::align);
    }
}

void CanvasAligner::align() {
    scheduled_ = false;
    std::vector<QwtPlot*> plots;
    for (const QPointer<QwtPlot>& plot : plots_) {
        if (plot) {
            plots.push_back(plot);
        }
    }
    // Left axes: the room each needs besides its tick labels (title, spacing) differs with
    // the title, so the labels' extents are padded to make the whole axes equally wide.
    std::vector<int> widths;
    std::vector<double> extents;
    for (QwtPlot* plot : plots) {
        QwtScaleWidget* axis = plot->axisWidget(QwtAxis::YLeft);
        axis->scaleDraw()->setMinimumExtent(0.0);
        extents.push_back(axis->scaleDraw()->extent(axis->font()));
        widths.push_back(axis->dimForLength(axis->height(), axis->font()));
    }
    const int widest = widths.empty() ? 0 : *std::max_element(widths.begin(), widths.end());
    int startDist = 0;
    int endDist = 0;
    int legendWidth = 0;
    for (std::size_t i = 0; i < plots.size(); ++i) {
        QwtScaleWidget* axis = plots[i]->axisWidget(QwtAxis::YLeft);
        axis->scaleDraw()->setMinimumExtent(extents[i] + (widest - widths[i]));
        int start = 0;
        int end = 0;
        QwtScaleWidget* time = plots[i]->axisWidget(QwtAxis::XBottom);
        time->setMinBorderDist(0, 0);
        time->getBorderDistHint(start, end);
        startDist = std::max(startDist, start);
        endDist = std::max(endDist, end);
        if (QwtAbstractLegend* legend = plots[i]->legend()) {
            legend->setMinimumWidth(0);
            legendWidth = std::max(legendWidth, legend->sizeHint().width());
        }
    }
    for (QwtPlot* plot : plots) {
        plot->axisWidget(QwtAxis::XBottom)->setMinBorderDist(startDist, endDist);
        if (QwtAbstractLegend* legend = plot->legend()) {
            legend->setMinimumWidth(legendWidth);
        }
        plot->updateLayout();
    }
}

} // namespace vgyro::ui
