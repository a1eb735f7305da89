#pragma once
// Bode plot of the fusion filters (common rate -> fused estimate) in one QwtPlot, so it
// exports like every other plot: log frequency axis, magnitude [dB] on the left axis drawn
// solid, phase [deg] on the right axis drawn dashed in the same colour, one legend entry per
// response (it hides both curves). The current q_omega is drawn strong, neighbouring decades
// faint. Vertical markers label bandwidths; a dashed guide marks -3 dB. The rubber band
// zooms both y axes.

#include "ui/plots/interactive_plot.hpp"

#include <QColor>
#include <QString>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace vgyro::ui {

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

class BodePlot : public InteractivePlot {
    Q_OBJECT

public:
    explicit BodePlot(QWidget* parent = nullptr);

    // Replaces the responses; throws std::invalid_argument when a response's three vectors
    // differ in length (the message names the response). Keeps the visibility of titles
    // shown before, and the view when the user has zoomed.
    void setResponses(std::vector<BodeCurveSpec> responses);
    // Replaces the bandwidth markers; markers at a frequency <= 0 or not finite are refused
    // (std::invalid_argument) since a log axis cannot show them.
    void setBandwidthMarkers(const std::vector<BandwidthMarker>& markers);

    int responseCount() const { return static_cast<int>(magnitudeCurves_.size()); }
    const QwtPlotCurve* magnitudeCurve(int index) const;
    const QwtPlotCurve* phaseCurve(int index) const;
    std::vector<const QwtPlotMarker*> bandwidthMarkers() const;

    // "f = 1.234 Hz" and magnitude and phase of every visible response at the nearest
    // frequency point.
    QString readoutText(const QPointF& position) const override;
    QString readoutAtFrequency(double frequencyHz) const;

private:
    std::vector<QwtPlotCurve*> magnitudeCurves_;
    std::vector<QwtPlotCurve*> phaseCurves_;
    std::vector<QwtPlotMarker*> markers_;
};

} // namespace vgyro::ui
