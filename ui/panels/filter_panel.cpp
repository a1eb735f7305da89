#include "ui/panels/filter_panel.hpp"

#include "ui/panels/log_spin_box.hpp"

#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

namespace vgyro::ui {

namespace {

const char* const kQOmegaMeaning =
    "q_omega: the direct model's rate random-walk density, sigma_omega = q_omega / 3600 "
    "(deg/s)/sqrt(s), in the paper's unit (\"deg/h\").\n"
    "Larger: the fused rate follows fast changes (wider bandwidth) but averages less noise "
    "away.\nSmaller: more noise reduction, slower response.";

} // namespace

FilterPanel::FilterPanel(QWidget* parent)
    : QWidget(parent)
    , slider_(new QSlider(Qt::Horizontal))
    , spinBox_(new LogSpinBox(kMinQOmega, kMaxQOmega))
    , bandwidthLabel_(new QLabel)
    , dcGainLabel_(new QLabel)
    , adaptive_(new AdaptiveModelBox) {
    const int decades = static_cast<int>(std::lround(std::log10(kMaxQOmega / kMinQOmega)));
    slider_->setRange(0, decades * kSliderStepsPerDecade);
    slider_->setTickPosition(QSlider::TicksBelow);
    slider_->setTickInterval(kSliderStepsPerDecade);
    slider_->setPageStep(kSliderStepsPerDecade);
    slider_->setToolTip(QString::fromUtf8(kQOmegaMeaning));
    slider_->setAccessibleName(QStringLiteral("q_omega slider"));
    spinBox_->setToolTip(QString::fromUtf8(kQOmegaMeaning));
    spinBox_->setSuffix(QStringLiteral(" deg/h"));
    spinBox_->setAccessibleName(QStringLiteral("q_omega"));

    auto* scale = new QLabel(QStringLiteral("1 ... 1e10 deg/h, one tick per decade"));
    scale->setEnabled(false);
    auto* differencing = new QLabel(
        QStringLiteral("The differencing model has no q_omega: its output does not move with it."));
    differencing->setWordWrap(true);
    differencing->setEnabled(false);

    auto* form = new QFormLayout;
    form->addRow(QStringLiteral("q_omega (direct)"), spinBox_);
    form->addRow(slider_);
    form->addRow(scale);
    form->addRow(QStringLiteral("-3 dB bandwidth"), bandwidthLabel_);
    form->addRow(QStringLiteral("DC gain"), dcGainLabel_);
    form->addRow(differencing);
    form->addRow(adaptive_);
    setLayout(form);

    connect(slider_, &QSlider::valueChanged, this, &FilterPanel::fromSlider);
    connect(spinBox_, &QDoubleSpinBox::valueChanged, this, &FilterPanel::fromSpinBox);
    setQOmega(1e4);
    clearResponse();
}

double FilterPanel::qOmega() const {
    return spinBox_->value();
}

void FilterPanel::setQOmega(double qOmega) {
    const QSignalBlocker blockSlider(slider_);
    const QSignalBlocker blockSpinBox(spinBox_);
    spinBox_->setValue(qOmega);
    slider_->setValue(static_cast<int>(
        std::lround(std::log10(spinBox_->value() / kMinQOmega) * kSliderStepsPerDecade)));
}

void FilterPanel::stepDecades(double decades) {
    slider_->setValue(slider_->value() +
                      static_cast<int>(std::lround(decades * kSliderStepsPerDecade)));
}

void FilterPanel::chooseQOmega(double qOmega) {
    setQOmega(qOmega);
    emit qOmegaChanged(spinBox_->value());
}

void FilterPanel::fromSlider(int position) {
    const double qOmega =
        kMinQOmega * std::pow(10.0, static_cast<double>(position) / kSliderStepsPerDecade);
    const QSignalBlocker block(spinBox_);
    spinBox_->setValue(qOmega);
    emit qOmegaChanged(spinBox_->value());
}

void FilterPanel::fromSpinBox(double qOmega) {
    const QSignalBlocker block(slider_);
    slider_->setValue(
        static_cast<int>(std::lround(std::log10(qOmega / kMinQOmega) * kSliderStepsPerDecade)));
    emit qOmegaChanged(qOmega);
}

void FilterPanel::showResponse(std::optional<double> bandwidthHz, bool bandwidthConverged,
                               double dcGain, double fsHz) {
    if (bandwidthHz) {
        bandwidthLabel_->setText(QStringLiteral("%1 Hz").arg(*bandwidthHz, 0, 'g', 4));
    } else if (bandwidthConverged) {
        bandwidthLabel_->setText(
            QStringLiteral("above Nyquist (%1 Hz): no -3 dB point").arg(0.5 * fsHz, 0, 'g', 4));
    } else {
        bandwidthLabel_->setText(QStringLiteral("not computed: the gain did not converge"));
    }
    dcGainLabel_->setText(dcGain > 0.0 ? QStringLiteral("%1 (%2 dB)")
                                             .arg(dcGain, 0, 'f', 6)
                                             .arg(20.0 * std::log10(dcGain), 0, 'g', 3)
                                       : QStringLiteral("0 (blocks a constant rate)"));
}

void FilterPanel::clearResponse() {
    bandwidthLabel_->setText(QStringLiteral("-"));
    dcGainLabel_->setText(QStringLiteral("-"));
}

} // namespace vgyro::ui
