#include "ui/plots/canvas_aligner.hpp"

#include <QTimer>
#include <algorithm>
#include <qwt_abstract_legend.h>
#include <qwt_legend.h>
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

namespace {

// What a member needs on its own: measured with the alignment taken off for a moment (plain
// member writes, no layout), so that aligning again with nothing changed costs no relayout.
struct NaturalSizes {
    double labelExtent = 0.0; // the left axis' tick labels
    int axisWidth = 0;        // the whole left axis, title included
    int timeStart = 0;        // the time axis' end margins
    int timeEnd = 0;
    int legendWidth = 0;
};

NaturalSizes naturalSizes(QwtPlot& plot) {
    NaturalSizes sizes;
    QwtScaleWidget* axis = plot.axisWidget(QwtAxis::YLeft);
    QwtScaleDraw* draw = axis->scaleDraw();
    const double minimumExtent = draw->minimumExtent();
    draw->setMinimumExtent(0.0);
    sizes.labelExtent = draw->extent(axis->font());
    sizes.axisWidth = axis->dimForLength(axis->height(), axis->font());
    draw->setMinimumExtent(minimumExtent);

    QwtScaleWidget* time = plot.axisWidget(QwtAxis::XBottom);
    int minStart = 0;
    int minEnd = 0;
    time->getMinBorderDist(minStart, minEnd);
    time->setMinBorderDist(0, 0);
    time->getBorderDistHint(sizes.timeStart, sizes.timeEnd);
    time->setMinBorderDist(minStart, minEnd);

    if (const auto* legend = qobject_cast<const QwtLegend*>(plot.legend())) {
        sizes.legendWidth = legend->QwtLegend::sizeHint().width(); // without the widening
    }
    return sizes;
}

} // namespace

void CanvasAligner::align() {
    scheduled_ = false;
    std::vector<QwtPlot*> plots;
    std::vector<NaturalSizes> sizes;
    for (const QPointer<QwtPlot>& plot : plots_) {
        if (plot) {
            plots.push_back(plot);
            sizes.push_back(naturalSizes(*plot));
        }
    }
    NaturalSizes widest;
    for (const NaturalSizes& s : sizes) {
        widest.axisWidth = std::max(widest.axisWidth, s.axisWidth);
        widest.timeStart = std::max(widest.timeStart, s.timeStart);
        widest.timeEnd = std::max(widest.timeEnd, s.timeEnd);
        widest.legendWidth = std::max(widest.legendWidth, s.legendWidth);
    }
    for (std::size_t i = 0; i < plots.size(); ++i) {
        bool changed = false;
        // The room a left axis needs besides its labels (title, spacing) differs with the
        // title, so the labels' extent is padded to make the whole axes equally wide.
        QwtScaleDraw* draw = plots[i]->axisWidget(QwtAxis::YLeft)->scaleDraw();
        const double extent = sizes[i].labelExtent + (widest.axisWidth - sizes[i].axisWidth);
        if (draw->minimumExtent() != extent) {
            draw->setMinimumExtent(extent);
            changed = true;
        }
        QwtScaleWidget* time = plots[i]->axisWidget(QwtAxis::XBottom);
        int start = 0;
        int end = 0;
        time->getMinBorderDist(start, end);
        if (start != widest.timeStart || end != widest.timeEnd) {
            time->setMinBorderDist(widest.timeStart, widest.timeEnd);
            changed = true;
        }
        QwtAbstractLegend* legend = plots[i]->legend();
        if (legend != nullptr && legend->minimumWidth() != widest.legendWidth) {
            legend->setMinimumWidth(widest.legendWidth);
            changed = true;
        }
        if (changed) {
            plots[i]->updateLayout();
        }
    }
}

} // namespace vgyro::ui
