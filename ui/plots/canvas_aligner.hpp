#pragma once
// Lines up the canvases of plots stacked in a column, so that equal times sit one above the
// other: every left axis takes the room of the widest (tick labels and title), every legend
// the width of the widest (for legends whose size hint honours their minimum width, as
// InteractivePlot's do), and every time axis the largest end margins. Re-aligns whenever a
// member's scales or legend change (once per event-loop pass, however many changed).

#include <QObject>
#include <QPointer>
#include <vector>

class QwtPlot;

namespace vgyro::ui {

class CanvasAligner : public QObject {
    Q_OBJECT

public:
    explicit CanvasAligner(QObject* parent = nullptr);

    // Adds a plot (not owned; a deleted plot leaves by itself).
    void addPlot(QwtPlot* plot);
    // Aligns now (also done by itself after any change of a member).
    void align();

private:
    void scheduleAlign();

    std::vector<QPointer<QwtPlot>> plots_;
    bool scheduled_ = false;
};

} // namespace vgyro::ui
