#include "ui/panels/log_spin_box.hpp"

#include <QKeyEvent>
#include <QLineEdit>
#include <QPalette>
#include <QToolTip>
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
    connect(this, &QDoubleSpinBox::valueChanged, this, &LogSpinBox::clearProblem);
}

QString LogSpinBox::textFromValue(double value) const {
    return QString::number(value, 'g', kSignificantDigits);
}

std::optional<double> LogSpinBox::parse(const QString& text) const {
    QString number = text.trimmed();
    if (!prefix().isEmpty() && number.startsWith(prefix().trimmed())) {
        number.remove(0, prefix().trimmed().size());
    }
    // The line edit keeps the suffix after the cursor: "1e5 deg/h" typed over a selection
    // reads "1e5 deg/h deg/h".
    const QString unit = suffix().trimmed();
    if (!unit.isEmpty()) {
        number.remove(unit);
    }
    bool ok = false;
    const double value = number.trimmed().toDouble(&ok);
    if (!ok || !(value >= minimum() && value <= maximum())) {
        return std::nullopt;
    }
    return value;
}

double LogSpinBox::valueFromText(const QString& text) const {
    return parse(text).value_or(value());
}

QValidator::State LogSpinBox::validate(QString& text, int& /*position*/) const {
    // Anything may be typed; a text that is no number in range is refused, visibly, on Enter.
    return parse(text) ? QValidator::Acceptable : QValidator::Intermediate;
}

void LogSpinBox::fixup(QString& /*text*/) const {
    // No silent correction: keyPressEvent and focusOutEvent say what is wrong.
}

void LogSpinBox::keyPressEvent(QKeyEvent* event) {
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (enter && !parse(text())) {
        refuse(text(), true);
        event->accept();
        return;
    }
    if (enter) {
        clearProblem();
    }
    QDoubleSpinBox::keyPressEvent(event);
}

void LogSpinBox::focusOutEvent(QFocusEvent* event) {
    if (!parse(text())) {
        refuse(text(), false); // leaving the box restores the value: say so
    } else {
        clearProblem();
    }
    QDoubleSpinBox::focusOutEvent(event);
}

void LogSpinBox::refuse(const QString& text, bool kept) {
    if (inputProblem_.isEmpty()) {
        normalToolTip_ = toolTip();
    }
    inputProblem_ =
        QStringLiteral("'%1' is not a number from %2 to %3%4%5")
            .arg(text.trimmed(), textFromValue(minimum()), textFromValue(maximum()), suffix(),
                 kept ? QStringLiteral(" (fix it and press Enter)")
                      : QStringLiteral("; kept %1%2").arg(textFromValue(value()), suffix()));
    QPalette marked = lineEdit()->palette();
    marked.setColor(QPalette::Base, QColor(255, 215, 215));
    lineEdit()->setPalette(marked);
    setToolTip(inputProblem_);
    QToolTip::showText(mapToGlobal(QPoint(0, height())), inputProblem_, this);
    Q_EMIT inputRefused(inputProblem_);
}

void LogSpinBox::clearProblem() {
    if (inputProblem_.isEmpty()) {
        return;
    }
    inputProblem_.clear();
    lineEdit()->setPalette(palette());
    setToolTip(normalToolTip_);
    QToolTip::hideText();
}

void LogSpinBox::stepBy(int steps) {
    const double next = value() * std::pow(10.0, steps / kStepsPerDecade);
    // Round to the grid of tenths of a decade so that stepping lands on 1e4, not 9.9999e3.
    const double onGrid =
        std::pow(10.0, std::round(std::log10(next) * kStepsPerDecade) / kStepsPerDecade);
    setValue(std::clamp(onGrid, minimum(), maximum()));
}

} // namespace vgyro::ui
