#pragma once
// The Tuning tab's plot: the direct model's figure of merit against q_omega [deg/h] on a log
// axis (an error against the reference on a log y axis, or the log-likelihood on a linear
// one), the differencing model's error as a flat line, a vertical marker at the current
// q_omega (it follows the slider) and a labelled point at the best q_omega. A left click
// that does not drag (a drag zooms) asks for the q_omega under the cursor.

#include "ui/plots/interactive_plot.hpp"

#include <QPoint>
#include <QString>
#include <optional>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;

namespace vgyro::ui {

struct TuningCurveSpec {
    QString valueTitle;              // the y axis: "1-sigma error [deg/s]", "log-likelihood [-]"
    bool logValues = false;          // a log y axis (errors); values must then be > 0
    std::vector<double> qOmegaDegH;  // ascending, > 0
    std::vector<double> values;      // one per q_omega
    std::optional<double> flatValue; // the differencing model's figure, if it has one
    double bestQOmegaDegH = 0.0;
    double bestValue = 0.0;
};

class TuningPlot : public InteractivePlot {
    Q_OBJECT
public:
    explicit TuningPlot(QWidget* parent = nullptr);
    // The markers while no curve is shown (detached: the plot does not own them then).
    ~TuningPlot() override;

    // Throws std::invalid_argument when the vectors differ in length, a q_omega is not > 0,
    // or a log y axis gets a value that is not > 0.
    void setCurve(TuningCurveSpec spec);
    void clear();
    void setCurrentQOmega(double qOmegaDegH);

    bool hasCurve() const { return direct_ != nullptr; }
    const QwtPlotCurve* directCurve() const { return direct_; }
    const QwtPlotCurve* flatCurve() const { return flat_; }
    const QwtPlotMarker* bestMarker() const { return best_; }
    const QwtPlotMarker* currentMarker() const { return current_; }
    // The canvas pixel of a q_omega (for clicks), and back.
    int pixelOfQOmega(double qOmegaDegH) const;
    double qOmegaAtPixel(int pixelX) const;

    // "q_omega = 1e+04 deg/h" and the curve's value at the nearest q_omega computed.
    QString readoutText(const QPointF& position) const override;

signals:
    void qOmegaClicked(double qOmegaDegH);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QString valueText(double value) const;

    TuningCurveSpec spec_;
    QwtPlotCurve* direct_ = nullptr;
    QwtPlotCurve* flat_ = nullptr;
    QwtPlotMarker* best_ = nullptr;    // owned by the plot
    QwtPlotMarker* current_ = nullptr; // owned by the plot
    std::optional<QPoint> pressedAt_;  // a left press on the canvas, until its release
};

} // namespace vgyro::ui
