#pragma once
// The centre of the main window: the Time, Bode, Allan and Tuning tabs above the statistics table
// (with a line saying what the statistics cover).

#include <QSplitter>
#include <QString>
#include <utility>
#include <vector>

class QLabel;
class QTabWidget;
class QwtPlot;

namespace vgyro::ui {

class AllanView;
class BodePlot;
class TableModel;
class TimeSeriesView;
class TuningView;

class PlotTabs : public QSplitter {
    Q_OBJECT
public:
    explicit PlotTabs(QWidget* parent = nullptr);

    TimeSeriesView* timeView() const { return timeView_; }
    BodePlot* bodePlot() const { return bodePlot_; }
    AllanView* allanView() const { return allanView_; }
    TuningView* tuningView() const { return tuningView_; }
    TableModel* statisticsModel() const { return statisticsModel_; }
    QLabel* statisticsSpan() const { return statisticsSpan_; }

    // The tabs with their menu titles, in order.
    std::vector<std::pair<QString, QWidget*>> tabs() const;
    void showTab(QWidget* tab);
    // Shows the tab "time", "bode", "allan" or "tuning"; false for another name.
    bool showTab(const QString& name);
    bool showsAllan() const;
    bool showsTuning() const;
    // The plot of the tab in view; on the Time and Bode tabs the one clicked last.
    QwtPlot* currentPlot() const;
    // Every plot with a file-name stem ("raw", "fused", "errors", "bode", "bode-phase", then
    // "adaptive_q_omega", "allan" and "tuning" once they have curves).
    std::vector<std::pair<QString, QwtPlot*>> namedPlots() const;

signals:
    void allanShown();
    void tuningShown();

private:
    QTabWidget* tabs_;
    TimeSeriesView* timeView_;
    BodePlot* bodePlot_;
    AllanView* allanView_;
    TuningView* tuningView_;
    TableModel* statisticsModel_;
    QLabel* statisticsSpan_;
};

} // namespace vgyro::ui
