#pragma once
// A spin box for values spanning many decades (q_omega, initial variances): shown in
// 'g' notation ("1e+04", "2.5e-09"), typed in any floating-point form, and stepped by a
// tenth of a decade per arrow press so that ten presses multiply by 10. Typed text is read
// with or without the suffix ("1e5", "1e5 deg/h"); a text that is no number in range stays in
// the box on Enter, marked, with the reason in its tool tip (inputProblem()), instead of
// silently going back to the old value.

#include <QDoubleSpinBox>
#include <QString>
#include <optional>

namespace vgyro::ui {

class LogSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    // minimum > 0: the steps are multiplicative.
    LogSpinBox(double minimum, double maximum, QWidget* parent = nullptr);

    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& position) const override;
    void fixup(QString& text) const override;
    void stepBy(int steps) override;

    // Why the last text given with Enter or on leaving the box was refused; empty once a
    // value is accepted.
    QString inputProblem() const { return inputProblem_; }

Q_SIGNALS:
    void inputRefused(const QString& problem);

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    // The number typed, without prefix and suffix; nothing when it is no number in range.
    std::optional<double> parse(const QString& text) const;
    void refuse(const QString& text, bool kept);
    void clearProblem();

    QString inputProblem_;
    QString normalToolTip_;
};

} // namespace vgyro::ui
