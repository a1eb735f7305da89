#pragma once
// The live flow: a serial port or a replay filtered block by block in the live filters' thread
// (LiveFusion). Frames of the rolling window go to the time plots at most 30 times a second,
// the window's statistics to the table once a second; panel changes reconfigure the filters.

#include "ui/controllers/fusion_flow.hpp"
#include "ui/panels/array_model_panel.hpp"

#include <memory>
#include <optional>

class QDoubleSpinBox;

namespace vgyro::ui {

class LiveFusion;
class LiveSource;

class LiveController : public FusionFlow {
    Q_OBJECT
public:
    // windowS: the spin box of the plots' time span [s], which this controller sets up.
    LiveController(const FlowViews& views, QDoubleSpinBox* windowS, QObject* parent);
    ~LiveController() override;

    // Starts filtering the source (what the live panel's Connect does); stops a running one.
    void start(std::shared_ptr<LiveSource> source);
    // The last picture stays.
    void stop();
    bool isRunning() const { return live_ != nullptr; }
    const LiveFusion* fusion() const { return live_.get(); }
    // Both filters again over everything buffered, with the current q_omega.
    void refilterHistory();
    // The plots' time span [s] (the spin box's value).
    double windowS() const;
    void setWindowS(double seconds);

    // The array model to put in the panel once a stream shows its gyro count (a live-only
    // session's, saved without data); used for the next stream with that many gyros.
    void setPendingArray(const ArrayParameters& parameters) { pendingArray_ = parameters; }

    void modelChanged() override;
    void tuningChanged() override;
    void timeRangeChanged(double, double) override {} // the statistics cover the window
    FusionResultPtr lastResult() const override { return lastFrame_; }
    QString sourceTitle() const override;
    std::optional<SampleSpan> viewedSpan() const override { return std::nullopt; }

signals:
    void started();
    // A live statistics table is on screen (about once a second while live).
    void statisticsShown();

private:
    void showFrame();
    void showLiveStatistics(const FusionResultPtr& result);

    QDoubleSpinBox* windowS_;
    std::unique_ptr<LiveFusion> live_;
    FusionResultPtr lastFrame_;
    std::optional<ArrayParameters> pendingArray_;
};

} // namespace vgyro::ui
