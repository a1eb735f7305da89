#pragma once
// What the main window asks of the data flow that feeds it: the offline flow (a recording
// filtered by the fusion worker) or the live flow (a stream filtered block by block). The
// window routes every panel change to the active flow and never asks which one it is; each
// flow shows its own results in the views it is given.

#include "core/io/table.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "core/pipeline/statistics_note.hpp"

#include <QObject>
#include <QString>
#include <optional>

class QLabel;

namespace vgyro::ui {

class ArrayModelPanel;
class BodePlot;
class FilterPanel;
class ReferencePanel;
class TableModel;
class TimeSeriesView;

// The widgets a flow shows its results in; the window owns them.
struct FlowViews {
    ArrayModelPanel* array = nullptr;
    FilterPanel* filter = nullptr;
    ReferencePanel* reference = nullptr;
    TimeSeriesView* time = nullptr;
    BodePlot* bode = nullptr;
    TableModel* statistics = nullptr;
    QLabel* statisticsSpan = nullptr; // what the statistics cover
    QLabel* statusSource = nullptr;   // the source and its shape
    QLabel* statusFrames = nullptr;   // warnings of the load, counters of the stream
    QLabel* statusRun = nullptr;      // the filters' state
};

class FusionFlow : public QObject {
    Q_OBJECT
public:
    FusionFlow(const FlowViews& views, QObject* parent);

    // The array model or the filter options changed: everything is filtered again.
    virtual void modelChanged() = 0;
    // q_omega or the reference changed.
    virtual void tuningChanged() = 0;
    // The time plots show t0S .. t1S [s] now.
    virtual void timeRangeChanged(double t0S, double t1S) = 0;

    // The result the exports and the Allan tab work on (null before the first one), the
    // source's name for their headers and the span the user looks at (nullopt: all of it).
    virtual FusionResultPtr lastResult() const = 0;
    virtual QString sourceTitle() const = 0;
    virtual std::optional<SampleSpan> viewedSpan() const = 0;

    // The statistics table of a result, as shown and exported: with the note (the Tuning
    // tab's best q_omega) when it was made for the result's data, reference and span.
    Table statistics(const FusionResultPtr& result) const;
    // Replaces the note and shows the last result's table again.
    void setStatisticsNote(std::optional<StatisticsNote> note);

signals:
    // A result is on screen.
    void resultShown();

protected:
    // The panels' array model, or nullopt with the problem shown in the array panel.
    std::optional<GyroArrayModel> panelArrayModel() const;
    // The statistics of a result in the table, the direct model's response in the filter
    // panel, and what the table covers.
    void showStatistics(const FusionResultPtr& result, const QString& spanText) const;

    FlowViews views_;

private:
    std::optional<StatisticsNote> note_;
};

} // namespace vgyro::ui
