#pragma once
// Keeps the time axes of several TimePlots in step: zooming, panning or wheel-zooming one
// moves the others to the same time range, and a reset of one resets all of them to the
// time span of all their data.

#include "ui/plots/time_plot.hpp"

#include <QObject>
#include <QPointer>
#include <optional>
#include <vector>

namespace vgyro::ui {

class TimeAxisGroup : public QObject {
    Q_OBJECT

public:
    explicit TimeAxisGroup(QObject* parent = nullptr);

    // Adds a plot (not owned; a deleted plot leaves the group by itself). A new member
    // takes the group's current range when the group has one.
    void addPlot(TimePlot* plot);
    void removePlot(TimePlot* plot);
    std::vector<TimePlot*> plots() const;

    // The range all members show, or nothing before the first change.
    std::optional<TimeRange> range() const { return range_; }

public Q_SLOTS:
    // Moves every member to t0S..t1S and emits rangeChanged.
    void setRange(double t0S, double t1S);
    // Resets every member's zoom; the time axes then show the span of all their data.
    void resetAll();

Q_SIGNALS:
    // The common visible time range changed (e.g. to compute statistics over the zoomed span).
    void rangeChanged(double t0S, double t1S);

private:
    void follow(const TimePlot* source, double t0S, double t1S);
    void onMemberReset();

    std::vector<QPointer<TimePlot>> plots_;
    std::optional<TimeRange> range_;
    bool syncing_ = false; // members' own signals are ignored while the group moves them
};

} // namespace vgyro::ui
