#include "ui/plots/last_clicked_plot.hpp"

#include <QEvent>
#include <qwt_plot.h>

namespace vgyro::ui {

LastClickedPlot::LastClickedPlot(std::vector<QwtPlot*> plots, QwtPlot* fallback, QObject* parent)
    : QObject(parent)
    , plots_(std::move(plots))
    , current_(fallback) {
    // A press on a plot counts: on its canvas (zoom, pan), its axes or its title.
    for (QwtPlot* plot : plots_) {
        plot->installEventFilter(this);
        for (QWidget* part : plot->findChildren<QWidget*>()) {
            part->installEventFilter(this);
        }
    }
}

bool LastClickedPlot::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress) {
        for (QwtPlot* plot : plots_) {
            if (watched == plot || plot->isAncestorOf(qobject_cast<QWidget*>(watched))) {
                current_ = plot;
                break;
            }
        }
    }
    return false; // the plot still handles the press
}

} // namespace vgyro::ui
