#pragma once
// The base of the vgyro plots: the shared look (PlotStyle), a checkable legend whose entries
// can stand for several items (a magnitude curve and its phase curve, an Allan curve and its
// error bars), and the mouse: rubber-band zoom (left drag), one step back (right click; at
// the first step it shows the whole data), whole data (Ctrl + right click, resetZoom()), pan
// (middle drag), zoom of the x axis around the cursor (wheel), and a cursor readout whose
// text each plot writes (readoutText). A change of the x axis from outside the rubber band
// (a linked plot's zoom, the wheel, a pan) is a zoom step too: right click goes back to the
// range before it, and a step back made by a linked plot pops the step here as well.

#include <QPalette>
#include <QPointF>
#include <QString>
#include <qwt_axis_id.h>
#include <qwt_plot.h>
#include <vector>

class QwtLegend;
class QwtPlotGrid;
class QwtPlotItem;
class QwtPlotPanner;
class QwtPlotTextLabel;
class QwtPlotZoomer;

namespace vgyro::ui {

class InteractivePlot : public QwtPlot {
    Q_OBJECT

public:
    // The smallest a plot gets in a layout [px]: four stacked time plots, the tab bar and the
    // statistics table fit a 640 px high window.
    static constexpr QSize kMinimumSize{200, 80};

    explicit InteractivePlot(QWidget* parent = nullptr);
    ~InteractivePlot() override;

    // What the cursor readout shows at `position` (xBottom, yLeft coordinates).
    virtual QString readoutText(const QPointF& position) const = 0;

    // The text shown centred on the canvas while the plot has no data.
    void setEmptyText(const QString& text);
    QString emptyText() const;
    bool isShowingEmptyText() const;

    // True after the user (or setTimeRange) zoomed or panned away from the whole data; new
    // data then keep the view instead of rescaling to the data.
    bool isZoomed() const { return zoomed_; }

public Q_SLOTS:
    // Rescales every axis to the data of the visible items and forgets the zoom steps.
    void resetZoom();
    // With setYFollowsVisibleX, fits the y axes to the curves over the visible x range first.
    void replot() override;

Q_SIGNALS:
    // Emitted by resetZoom() (called directly, by Ctrl + right click, or by stepping back to
    // the first zoom step).
    void zoomReset();

protected:
    // Attaches `main` (with a checkable legend entry) and its companions, all shown or
    // hidden together; the plot owns them until clearEntries().
    void addEntry(QwtPlotItem* main, const std::vector<QwtPlotItem*>& companions, bool shown);
    // Detaches and deletes every entry item and companion.
    void clearEntries();
    // Shows or hides an entry and its companions and updates its legend check box.
    void setEntryShown(QwtPlotItem* main, bool shown);
    // Called after an entry was shown or hidden from the legend or setEntryShown.
    virtual void entryShownChanged(QwtPlotItem* main, bool shown);

    // A zoomer for another pair of axes, driven by the same rubber band (a second y axis).
    void addAxisZoomer(QwtAxisId xAxis, QwtAxisId yAxis);
    // Without data the plot shows its title, axis titles and the empty-state text: no grid
    // and no scale numbers.
    void setHasData(bool hasData);
    // Rescales to the data without emitting zoomReset (new data, not a user action).
    void fitToData();
    // Marks the view as zoomed or panned by the user.
    void setZoomed(bool zoomed) { zoomed_ = zoomed; }
    // The y axes fit the visible part of the curves when only the x range was chosen (a linked
    // plot's zoom, the wheel), not the whole data: a curve is not flattened by a zoom in
    // time. A rubber band or a pan chooses y as well and ends it until the next reset.
    void setYFollowsVisibleX(bool follows) { yFollowsX_ = follows; }

    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    class ReadoutZoomer;
    struct Entry {
        QwtPlotItem* main = nullptr;
        std::vector<QwtPlotItem*> companions;
    };

    void onLegendChecked(const QVariant& itemInfo, bool on);
    void onZoomed();
    void onXScaleChanged();
    void fitYToVisibleX();
    void zoomXAroundPixel(double pixelX, double factor);
    void refreshLegendCheck(QwtPlotItem* main, bool shown);
    const Entry* findEntry(const QwtPlotItem* main) const;

    QwtLegend* legend_ = nullptr;
    std::vector<QwtPlotZoomer*> zoomers_; // the first one shows the readout
    QwtPlotPanner* panner_ = nullptr;
    QwtPlotTextLabel* emptyLabel_ = nullptr;
    QwtPlotGrid* grid_ = nullptr;
    QPalette scalePalette_; // the scales' colours while there is data
    std::vector<Entry> entries_;
    bool zoomed_ = false;
    bool hasData_ = false;
    bool zoomerRescaling_ = false; // the rubber band's zoomer sets the axes
    bool fitting_ = false;         // fitToData sets the axes and restarts the zoom steps
    bool yFollowsX_ = false;
    bool yChosen_ = false; // the user chose the y range (rubber band, pan)
};

} // namespace vgyro::ui
