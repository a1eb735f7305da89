#include "ui/plots/time_axis_group.hpp"

#include <algorithm>

namespace vgyro::ui {

TimeAxisGroup::TimeAxisGroup(QObject* parent)
    : QObject(parent) {}

void TimeAxisGroup::addPlot(TimePlot* plot) {
    if (plot == nullptr || std::find(plots_.begin(), plots_.end(), plot) != plots_.end()) {
        return;
    }
    plots_.emplace_back(plot);
    connect(plot, &TimePlot::timeRangeChanged, this,
            [this, plot](double t0S, double t1S) { follow(plot, t0S, t1S); });
    connect(plot, &InteractivePlot::zoomReset, this, &TimeAxisGroup::onMemberReset);
    connect(plot, &QObject::destroyed, this, [this](QObject*) {
        std::erase_if(plots_, [](const QPointer<TimePlot>& p) { return p.isNull(); });
    });
    if (range_) {
        plot->setTimeRange(range_->t0S, range_->t1S);
    }
}

void TimeAxisGroup::removePlot(TimePlot* plot) {
    if (plot == nullptr) {
        return;
    }
    disconnect(plot, nullptr, this, nullptr);
    std::erase_if(plots_, [plot](const QPointer<TimePlot>& p) { return p == plot; });
}

std::vector<TimePlot*> TimeAxisGroup::plots() const {
    std::vector<TimePlot*> members;
    for (const QPointer<TimePlot>& plot : plots_) {
        if (plot) {
            members.push_back(plot);
        }
    }
    return members;
}

void TimeAxisGroup::setRange(double t0S, double t1S) {
    follow(nullptr, t0S, t1S);
}

void TimeAxisGroup::follow(const TimePlot* source, double t0S, double t1S) {
    if (syncing_ || !(t0S < t1S)) {
        return;
    }
    syncing_ = true;
    for (TimePlot* plot : plots()) {
        if (plot != source) {
            plot->setTimeRange(t0S, t1S);
        }
    }
    syncing_ = false;
    range_ = TimeRange{t0S, t1S};
    Q_EMIT rangeChanged(t0S, t1S);
}

void TimeAxisGroup::resetAll() {
    syncing_ = true;
    std::optional<TimeRange> all;
    for (TimePlot* plot : plots()) {
        plot->resetZoom();
        if (const std::optional<TimeRange> span = plot->dataTimeRange()) {
            all = all ? TimeRange{std::min(all->t0S, span->t0S), std::max(all->t1S, span->t1S)}
                      : *span;
        }
    }
    syncing_ = false;
    if (all && all->t0S < all->t1S) {
        follow(nullptr, all->t0S, all->t1S);
    }
}

void TimeAxisGroup::onMemberReset() {
    if (!syncing_) {
        resetAll();
    }
}

} // namespace vgyro::ui
