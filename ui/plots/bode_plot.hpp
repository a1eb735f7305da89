#pragma once
// Bode plot of the fusion filters (common rate -> fused estimate): two stacked plots sharing
// the log frequency axis, magnitude [dB] above with a dashed -3 dB guide, phase [deg] below,
// each with its own y axis and zero. Zooming, panning or wheel-zooming the frequency of one
// moves the other; a reset resets both. One legend entry per response in each plot hides the
// response in both. The current q_omega is drawn strong, neighbouring decades faint.
// Vertical markers label bandwidths (labelled on the magnitude plot, lines on both). Exports
// take one QwtPlot each: magnitudePlot() ("bode") and phasePlot() ("bode-phase").
// While the plot is hidden (another tab in view), new responses and markers are only kept:
// the curves are built when it is shown or read (every q_omega move replaces them all, and
// nobody looks at them meanwhile).

#include "ui/plots/interactive_plot.hpp"

#include <QColor>
#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace vgyro::ui {

class CanvasAligner;
class LastClickedPlot;

struct BodeCurveSpec {
    QString title;
    std::vector<double> frequencyHz; // ascending, > 0
    std::vector<double> magnitudeDb;
    std::vector<double> phaseDeg;
    QColor color;
    bool strong = true; // false: a faint, thin curve (a neighbouring q_omega)
};

struct BandwidthMarker {
    QString label; // e.g. "direct q=1e4: 10.5 Hz"
    double frequencyHz = 0.0;
    QColor color;
};

class BodeAxisPlot;

class BodePlot : public QWidget {
    Q_OBJECT

public:
    explicit BodePlot(QWidget* parent = nullptr);

    // Replaces the responses; throws std::invalid_argument when a response's three vectors
    // differ in length (the message names the response). Keeps the visibility of titles
    // shown before, and the view when the user has zoomed.
    void setResponses(std::vector<BodeCurveSpec> responses);
    // Replaces the bandwidth markers; markers at a frequency <= 0 or not finite are refused
    // (std::invalid_argument) since a log axis cannot show them.
    void setBandwidthMarkers(std::vector<BandwidthMarker> markers);
    // True while responses or markers wait for the plot to be shown or read, for tests.
    bool hasPendingChanges() const { return pending_.responses || pending_.markers; }

    // The readers below build what waits first.

    int responseCount() const;
    const QwtPlotCurve* magnitudeCurve(int index) const;
    const QwtPlotCurve* phaseCurve(int index) const;
    // The labelled markers of the magnitude plot.
    std::vector<const QwtPlotMarker*> bandwidthMarkers() const;

    // "f = 1.234 Hz" and magnitude and phase of every visible response at the nearest
    // frequency point (the readout of both plots).
    QString readoutAtFrequency(double frequencyHz) const;

    InteractivePlot* magnitudePlot() const;
    InteractivePlot* phasePlot() const;
    // The one of the two clicked last, the magnitude plot until then (File > Export >
    // Current plot).
    InteractivePlot* currentPlot() const;
    // The title above the magnitude plot.
    void setTitle(const QString& title);
    void setEmptyText(const QString& text);
    bool isZoomed() const;

public Q_SLOTS:
    void resetZoom();

protected:
    void showEvent(QShowEvent* event) override;

private:
    // What setResponses and setBandwidthMarkers left for later.
    struct Pending {
        std::optional<std::vector<BodeCurveSpec>> responses;
        std::optional<std::vector<BandwidthMarker>> markers;
    };

    void followFrequency(BodeAxisPlot& from, BodeAxisPlot& to);
    void followVisibility(const BodeAxisPlot& from, const QwtPlotItem* curve, bool shown);
    // Builds the curves and markers that wait (const: the readers build on demand).
    void buildPending() const;
    void buildResponses(std::vector<BodeCurveSpec> responses) const;
    void buildMarkers(const std::vector<BandwidthMarker>& markers) const;

    BodeAxisPlot* magnitude_;
    BodeAxisPlot* phase_;
    CanvasAligner* aligner_;
    LastClickedPlot* clicked_;
    // Built from the responses and markers on demand (buildPending), hence mutable.
    mutable std::vector<QwtPlotCurve*> magnitudeCurves_;
    mutable std::vector<QwtPlotCurve*> phaseCurves_;
    mutable std::vector<QwtPlotMarker*> markers_; // labelled, on the magnitude plot
    mutable std::vector<QwtPlotMarker*> phaseMarkers_;
    mutable Pending pending_;
    mutable bool syncing_ = false; // one plot follows the other
};

} // namespace vgyro::ui
