#include "ui/panels/log_spin_box.hpp"

#include <QRegularExpression>
#include <algorithm>
#include <cmath>

namespace vgyro::ui {

namespace {

constexpr double kStepsPerDecade = 10.0;
constexpr int kSignificantDigits = 6;

} // namespace

LogSpinBox::LogSpinBox(double minimum, double maximum, QWidget* parent)
    : QDoubleSpinBox(parent) {
    // QDoubleSpinBox rounds to `decimals` places: keep enough for the smallest value.
    setDecimals(323);
    setRange(minimum, maximum);
    setKeyboardTracking(false);
    setAccelerated(true);
}

QString LogSpinBox::textFromValue(double value) const {
    return QString::number(value, 'g', kSignificantDigits);
}

double LogSpinBox::valueFromText(const QString& text) const {
    return text.trimmed().toDouble();
}

QValidator::State LogSpinBox::validate(QString& text, int& /*position*/) const {
    const QString trimmed = text.trimmed();
    bool ok = false;
    const double value = trimmed.toDouble(&ok);
    if (ok && value >= minimum() && value <= maximum()) {
        return QValidator::Acceptable;
    }
    // Partial input on the way to a number: "1e", "2.", "-".
    static const QRegularExpression partial(QStringLiteral("^[0-9]*\\.?[0-9]*([eE][+-]?[0-9]*)?$"));
    return partial.match(trimmed).hasMatch() ? QValidator::Intermediate : QValidator::Invalid;
}

void LogSpinBox::stepBy(int steps) {
    const double next = value() * std::pow(10.0, steps / kStepsPerDecade);
    // Round to the grid of tenths of a decade so that stepping lands on 1e4, not 9.9999e3.
    const double onGrid =
        std::pow(10.0, std::round(std::log10(next) * kStepsPerDecade) / kStepsPerDecade);
    setValue(std::clamp(onGrid, minimum(), maximum()));
}

} // namespace vgyro::ui
