#pragma once
// Which of several plots shown together (the time tab's four, the Bode tab's two) the user
// clicked last: what "current plot" means for an export.

#include <QObject>
#include <vector>

class QwtPlot;

namespace vgyro::ui {

class LastClickedPlot : public QObject {
    Q_OBJECT
public:
    // fallback: the plot meant until one is clicked.
    LastClickedPlot(std::vector<QwtPlot*> plots, QwtPlot* fallback, QObject* parent);

    QwtPlot* current() const { return current_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    std::vector<QwtPlot*> plots_;
    QwtPlot* current_;
};

} // namespace vgyro::ui
