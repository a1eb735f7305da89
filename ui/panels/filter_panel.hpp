#pragma once
// The direct model's tuning: q_omega on a logarithmic slider from 1 to 1e10 (the paper's
// unit) with a spin box for exact values, and what the current value means: the -3 dB
// bandwidth and the DC gain of the direct filter. The differencing model has no q_omega; the
// adaptive model (its switch and parameters below) chooses its own.

#include "ui/panels/adaptive_model_box.hpp"

#include <QWidget>
#include <optional>

class QLabel;
class QSlider;

namespace vgyro::ui {

class LogSpinBox;

class FilterPanel : public QWidget {
    Q_OBJECT
public:
    explicit FilterPanel(QWidget* parent = nullptr);

    double qOmega() const;
    // Moves slider and spin box without emitting qOmegaChanged.
    void setQOmega(double qOmega);
    // Moves the slider by `decades` (to the nearest tick, within the range), as a user would.
    void stepDecades(double decades);
    // Sets q_omega and emits qOmegaChanged, as the user's slider move does (a click on the
    // Tuning tab's curve, "Use best q_omega").
    void chooseQOmega(double qOmega);
    // The figures of the current q_omega, once the worker has them.
    void showResponse(std::optional<double> bandwidthHz, bool bandwidthConverged, double dcGain,
                      double fsHz);
    void clearResponse();
    AdaptiveModelBox* adaptiveModel() const { return adaptive_; }

    static constexpr double kMinQOmega = 1.0;
    static constexpr double kMaxQOmega = 1e10;
    static constexpr int kSliderStepsPerDecade = 100;

signals:
    // While the slider is dragged, on every position: the worker supersedes stale runs.
    void qOmegaChanged(double qOmega);

private:
    void fromSlider(int position);
    void fromSpinBox(double qOmega);

    QSlider* slider_;
    LogSpinBox* spinBox_;
    QLabel* bandwidthLabel_;
    QLabel* dcGainLabel_;
    AdaptiveModelBox* adaptive_;
};

} // namespace vgyro::ui
