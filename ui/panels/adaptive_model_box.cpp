#include "ui/panels/adaptive_model_box.hpp"

#include "ui/panels/log_spin_box.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

namespace vgyro::ui {

namespace {

const char* const kMeaning =
    "The adaptive direct model: a bank of direct models with log-spaced q_omega, mixed by an "
    "interacting multiple model, so q_omega follows the motion (low when still, high when "
    "moving). Its effective q_omega over time is the fourth time plot "
    "(docs/adaptive-model.md).";

} // namespace

AdaptiveModelBox::AdaptiveModelBox(QWidget* parent)
    : QGroupBox(QStringLiteral("adaptive model"), parent)
    , minQOmega_(new LogSpinBox(kMinBankQOmega, kMaxBankQOmega))
    , maxQOmega_(new LogSpinBox(kMinBankQOmega, kMaxBankQOmega))
    , perDecade_(new QSpinBox)
    , switchRate_(new QDoubleSpinBox) {
    setCheckable(true);
    setToolTip(QString::fromUtf8(kMeaning));
    setAccessibleName(QStringLiteral("adaptive model"));
    minQOmega_->setSuffix(QStringLiteral(" deg/h"));
    maxQOmega_->setSuffix(QStringLiteral(" deg/h"));
    minQOmega_->setAccessibleName(QStringLiteral("adaptive bank lowest q_omega"));
    maxQOmega_->setAccessibleName(QStringLiteral("adaptive bank highest q_omega"));
    minQOmega_->setToolTip(QStringLiteral("the bank's lowest q_omega [deg/h]"));
    maxQOmega_->setToolTip(QStringLiteral("the bank's highest q_omega [deg/h]"));
    perDecade_->setRange(1, kMaxModelsPerDecade);
    perDecade_->setToolTip(QStringLiteral("bank models per decade of q_omega (log-spaced)"));
    switchRate_->setRange(0.001, 100.0);
    switchRate_->setDecimals(3);
    switchRate_->setSingleStep(0.05);
    switchRate_->setSuffix(QStringLiteral(" /s"));
    switchRate_->setToolTip(
        QStringLiteral("expected motion changes per second: lower smooths still segments more"));

    auto* bank = new QHBoxLayout;
    bank->addWidget(minQOmega_, 1);
    bank->addWidget(new QLabel(QStringLiteral("..")));
    bank->addWidget(maxQOmega_, 1);
    auto* form = new QFormLayout(this);
    form->addRow(QStringLiteral("q_omega bank"), bank);
    form->addRow(QStringLiteral("models per decade"), perDecade_);
    form->addRow(QStringLiteral("switch rate"), switchRate_);

    setChoice(true, AdaptiveOptions{});
    connect(this, &QGroupBox::toggled, this, &AdaptiveModelBox::changed);
    connect(minQOmega_, &QDoubleSpinBox::valueChanged, this, &AdaptiveModelBox::onEdited);
    connect(maxQOmega_, &QDoubleSpinBox::valueChanged, this, &AdaptiveModelBox::onEdited);
    connect(perDecade_, &QSpinBox::valueChanged, this, &AdaptiveModelBox::onEdited);
    connect(switchRate_, &QDoubleSpinBox::valueChanged, this, &AdaptiveModelBox::onEdited);
}

bool AdaptiveModelBox::enabled() const {
    return isChecked();
}

AdaptiveOptions AdaptiveModelBox::options() const {
    return {minQOmega_->value(), maxQOmega_->value(), perDecade_->value(), switchRate_->value()};
}

std::optional<AdaptiveOptions> AdaptiveModelBox::choice() const {
    return enabled() ? std::optional(options()) : std::nullopt;
}

void AdaptiveModelBox::setChoice(bool enabled, const AdaptiveOptions& options) {
    validate(options);
    const QSignalBlocker block(this);
    const QSignalBlocker blockMin(minQOmega_);
    const QSignalBlocker blockMax(maxQOmega_);
    const QSignalBlocker blockPerDecade(perDecade_);
    const QSignalBlocker blockRate(switchRate_);
    setChecked(enabled);
    minQOmega_->setValue(options.minQOmegaDegH);
    maxQOmega_->setValue(options.maxQOmegaDegH);
    perDecade_->setValue(options.modelsPerDecade);
    switchRate_->setValue(options.switchRatePerS);
}

void AdaptiveModelBox::onEdited() {
    // A bank with min > max is a step on the way to another valid one: no run for it.
    if (minQOmega_->value() <= maxQOmega_->value()) {
        emit changed();
    }
}

} // namespace vgyro::ui
