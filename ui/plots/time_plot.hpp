#pragma once
// One time plot (x: "time [s]"): raw channels, fused rates or errors, drawn from SeriesViews
// over the published results. Long curves are decimated per pixel column: from the series'
// min/max envelope when many samples share a column, else by Qwt (FilterPointsAggressive
// keeps the first, lowest, highest and last point of each column), so no sample's extreme is
// lost. The curves'
// visibility survives setCurves for curves whose title stays the same, so a re-filter does not
// re-show what the user hid. Only the samples in the visible time range are mapped (the x values
// must ascend).

#include "core/pipeline/series_summary.hpp"
#include "core/pipeline/series_view.hpp"
#include "ui/plots/interactive_plot.hpp"
#include "ui/plots/time_range.hpp"

#include <QColor>
#include <QString>
#include <QStringList>
#include <optional>
#include <utility>
#include <vector>

class QwtPlotCurve;
class QwtPlotTextLabel;

namespace vgyro::ui {

struct TimeCurve {
    QString title; // legend text, also the identity that keeps the visibility
    SeriesView series;
    QColor color;
    double widthPx = 1.0;
    bool visible = true; // used for titles the plot has not shown before
    // The series' bounds and envelope, computed where the series was made; null: setCurves
    // computes it (fine for short series, a scan of every sample on the GUI thread otherwise).
    SeriesSummaryPtr summary;
};

class TimePlot : public InteractivePlot {
    Q_OBJECT

public:
    // yQuantity and yUnit make the y axis title "quantity [unit]" (e.g. "rate", "deg/s");
    // the unit also follows each value in the cursor readout.
    TimePlot(const QString& yQuantity, const QString& yUnit, QWidget* parent = nullptr);

    // Replaces the curves. A title that was shown before keeps its visibility, a new one
    // takes TimeCurve::visible. The view is kept when the user has zoomed, otherwise the
    // axes fit the new data. No curve (or only empty ones) shows the empty-state text. The
    // same curves over the same series change nothing and replot nothing.
    void setCurves(std::vector<TimeCurve> curves);
    void setCurveVisible(const QString& title, bool visible);
    QStringList visibleCurveTitles() const;
    QStringList curveTitles() const;
    const QwtPlotCurve* curve(const QString& title) const;
    // True when the curve's last drawing on the canvas blended a kept image (CurveLayer), for
    // tests.
    bool curveDrawnFromImage(const QString& title) const;

    // A line in the canvas' top left corner, on a background of its own (empty: none). Where
    // the title would lay the whole plot out again at each change, this repaints the canvas
    // only: for what changes with every q_omega step (the direct model's q_omega).
    void setCanvasNote(const QString& text);
    QString canvasNote() const;
    bool isCanvasNoteShown() const;

    // Stacked above another time plot on screen, the time axis title is left to the plot
    // below, for canvas height; an exported plot stands alone and has it (plot_export).
    void setTimeAxisTitleShown(bool shown);
    bool isTimeAxisTitleShown() const;

    TimeRange visibleTimeRange() const;
    // The time span of the data of all curves (visible or not), if there is any.
    std::optional<TimeRange> dataTimeRange() const;

    // "t = 12.345 s" and the nearest sample of every visible curve at that time.
    QString readoutText(const QPointF& position) const override;
    QString readoutAtTime(double timeS) const;

public Q_SLOTS:
    // Shows t0S..t1S (t0S < t1S) without emitting timeRangeChanged.
    void setTimeRange(double t0S, double t1S);

Q_SIGNALS:
    // The visible time range changed (zoom, pan, wheel, reset or new data), not emitted for
    // setTimeRange.
    void timeRangeChanged(double t0S, double t1S);

protected:
    // As many y ticks as the canvas has room for, so that their labels never overlap.
    void resizeEvent(QResizeEvent* event) override;

private:
    void onTimeScaleChanged();
    QwtPlotCurve* findCurve(const QString& title) const;
    // True when `curves` have the titles, colours and widths of the curves shown, in order.
    bool sameCurvesAs(const std::vector<TimeCurve>& curves) const;
    // True when those curves also show the same series (the same buffers) with their summaries.
    bool sameDataAs(const std::vector<TimeCurve>& curves) const;
    // New plot items (and legend entries) for `curves`; titles shown before keep their
    // visibility.
    void replaceCurves(std::vector<TimeCurve> curves);
    // "quantity [unit]" on a y axis long enough for it, else the unit alone (smaller, or none
    // on a canvas a few lines high), on one line: Qwt wraps a title longer than its axis onto
    // two lines, cut at both ends.
    void fitYAxisTitle();

    QString yQuantity_;
    QString yUnit_;
    QwtPlotTextLabel* note_;            // owned by the plot
    std::vector<QwtPlotCurve*> curves_; // in setCurves order, owned as plot entries
    bool settingTimeRange_ = false;
};

} // namespace vgyro::ui
