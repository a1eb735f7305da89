#pragma once
// The four time plots, their time axes kept in step: raw gyro channels, fused rates
// (reference, direct, differencing, adaptive and one gyro to compare), errors against the
// reference, and the adaptive model's effective q_omega (log axis). Draws straight from the
// recording and the published fusion result.

#include "core/pipeline/fusion_result.hpp"

#include <QWidget>
#include <list>
#include <memory>
#include <vector>

class QComboBox;

namespace vgyro::ui {

class CanvasAligner;
class LastClickedPlot;
class TimeAxisGroup;
class TimePlot;

class TimeSeriesView : public QWidget {
    Q_OBJECT
public:
    explicit TimeSeriesView(QWidget* parent = nullptr);

    // A new source: the raw plot at once, the others cleared until the filters are done.
    // channelSummaries: one per gyro, or empty (then the plots summarise the channels).
    void showRecording(std::shared_ptr<const Recording> recording,
                       std::vector<SeriesSummaryPtr> channelSummaries = {});
    void showResult(const FusionResultPtr& result);
    // A live snapshot (the last seconds): raw and fused plots from the result's own recording,
    // the axes following the newest sample unless the user has zoomed.
    void showLive(const FusionResultPtr& result);
    void resetZoom();

    TimePlot* rawPlot() const { return raw_; }
    TimePlot* fusedPlot() const { return fused_; }
    TimePlot* errorPlot() const { return errors_; }
    TimePlot* qOmegaPlot() const { return qOmega_; }
    std::vector<TimePlot*> plots() const { return {raw_, fused_, errors_, qOmega_}; }
    // The plot clicked last, the fused one until then (what File > Export > Current plot
    // writes).
    TimePlot* currentPlot() const;
    TimeAxisGroup* axisGroup() const { return axes_; }
    // The gyro drawn beside the fused rates (0-based).
    int comparedGyro() const;
    void setComparedGyro(int gyro);

signals:
    // The common visible time range changed by the user (zoom, pan, reset).
    void timeRangeChanged(double t0S, double t1S);

private:
    void setRecording(std::shared_ptr<const Recording> recording,
                      std::vector<SeriesSummaryPtr> channelSummaries);
    SeriesSummaryPtr channelSummary(int gyro) const;
    void showFused();

    TimePlot* raw_;
    TimePlot* fused_;
    TimePlot* errors_;
    TimePlot* qOmega_;
    TimeAxisGroup* axes_;
    CanvasAligner* aligner_;
    LastClickedPlot* clicked_;
    QComboBox* comparedGyro_;
    std::shared_ptr<const Recording> recording_;
    std::vector<SeriesSummaryPtr> channelSummaries_; // of recording_, or empty
    FusionResultPtr result_;
    // The error views drawn lately, most recent first; each keeps the result it was made of (and
    // so the series it reads) alive. A result's view of the same samples is replaced by the kept
    // one, so that its curve keeps the owner its kept images are keyed on (CurveLayer): an error
    // view's owner is the result, which is new at every delivery, also when a step back to a
    // recent q_omega is answered from the cache. Before, the error plot stroked its direct and
    // differencing curves again at every step.
    // (A list: GCC 12 warns of null dereferences in a vector's moves of shared pointers.)
    std::list<SeriesView> recentErrorViews_;
    // Enough for the gyro's, the differencing and the adaptive model's error and the direct
    // model's of its last CurveLayer::kRecentDrawings results.
    static constexpr std::size_t kRecentErrorViews = 6;
    SeriesView recentErrorView(SeriesView view);
    // The pen of the reference and the estimates, a little heavier than the raw gyros'.
    static constexpr double kEstimateWidthPx = 1.5;
    double estimateWidthPx_ = kEstimateWidthPx;
};

} // namespace vgyro::ui
