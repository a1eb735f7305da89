#pragma once
// A spin box for values spanning many decades (q_omega, initial variances): shown in
// 'g' notation ("1e+04", "2.5e-09"), typed in any floating-point form, and stepped by a
// tenth of a decade per arrow press so that ten presses multiply by 10.

#include <QDoubleSpinBox>

namespace vgyro::ui {

class LogSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    // minimum > 0: the steps are multiplicative.
    LogSpinBox(double minimum, double maximum, QWidget* parent = nullptr);

    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& position) const override;
    void stepBy(int steps) override;
};

} // namespace vgyro::ui
