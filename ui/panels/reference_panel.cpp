#include "ui/panels/reference_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace vgyro::ui {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QDoubleSpinBox* valueBox(double minimum, double maximum, const QString& suffix, int decimals) {
    auto* box = new QDoubleSpinBox;
    box->setRange(minimum, maximum);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    return box;
}

// One page of the stacked fields: a form with the given rows.
QWidget* page(std::initializer_list<std::pair<QString, QWidget*>> rows) {
    auto* widget = new QWidget;
    auto* form = new QFormLayout(widget);
    form->setContentsMargins(0, 0, 0, 0);
    for (const auto& [label, field] : rows) {
        form->addRow(label, field);
    }
    return widget;
}

} // namespace

ReferencePanel::ReferencePanel(QWidget* parent)
    : QWidget(parent)
    , mode_(new QComboBox)
    , fields_(new QStackedWidget)
    , constant_(valueBox(-1e6, 1e6, QStringLiteral(" deg/s"), 4))
    , amplitude_(valueBox(0.0, 1e6, QStringLiteral(" deg/s"), 4))
    , frequency_(valueBox(1e-6, 1e6, QStringLiteral(" Hz"), 6))
    , phase_(valueBox(-360.0, 360.0, QStringLiteral(" deg"), 3))
    , offset_(valueBox(-1e6, 1e6, QStringLiteral(" deg/s"), 4))
    , fitMin_(valueBox(1e-6, 1e6, QStringLiteral(" Hz"), 6))
    , fitMax_(valueBox(1e-6, 1e6, QStringLiteral(" Hz"), 6))
    , fitted_(new QLabel) {
    mode_->addItem(QStringLiteral("the data's reference column"));
    mode_->addItem(QStringLiteral("none (no error statistics)"));
    mode_->addItem(QStringLiteral("constant rate"));
    mode_->addItem(QStringLiteral("sinusoid"));
    mode_->addItem(QStringLiteral("sinusoid fitted to the data"));
    mode_->setToolTip(QStringLiteral(
        "The true rate the estimates are compared with. A fitted sinusoid uses the reference "
        "column when there is one, else the mean of the gyros."));
    fitted_->setWordWrap(true);

    fields_->addWidget(new QWidget);
    fields_->addWidget(new QWidget);
    fields_->addWidget(page({{QStringLiteral("rate"), constant_}}));
    fields_->addWidget(page({{QStringLiteral("amplitude"), amplitude_},
                             {QStringLiteral("frequency"), frequency_},
                             {QStringLiteral("phase"), phase_},
                             {QStringLiteral("offset"), offset_}}));
    fields_->addWidget(page({{QStringLiteral("search from"), fitMin_},
                             {QStringLiteral("to"), fitMax_},
                             {QString(), fitted_}}));
    setValues(Values{});

    auto* form = new QFormLayout;
    form->addRow(QStringLiteral("true rate"), mode_);
    form->addRow(fields_);
    setLayout(form);

    showFields(0);
    connect(mode_, &QComboBox::currentIndexChanged, this, [this](int index) {
        showFields(index);
        fitted_->clear();
        emit changed();
    });
    for (QDoubleSpinBox* box :
         {constant_, amplitude_, frequency_, phase_, offset_, fitMin_, fitMax_}) {
        connect(box, &QDoubleSpinBox::valueChanged, this, &ReferencePanel::changed);
    }
}

void ReferencePanel::showFields(int index) {
    // The panel as tall as the fields of this mode, not of the mode with the most fields:
    // a stacked widget sizes itself by the pages whose size policy is not Ignored.
    for (int page = 0; page < fields_->count(); ++page) {
        const auto policy = page == index ? QSizePolicy::Preferred : QSizePolicy::Ignored;
        fields_->widget(page)->setSizePolicy(policy, policy);
    }
    fields_->setCurrentIndex(index);
    fields_->updateGeometry();
}

void ReferencePanel::setSource(bool hasReferenceColumn, double fsHz) {
    auto* model = qobject_cast<QStandardItemModel*>(mode_->model());
    model->item(static_cast<int>(Mode::Column))->setEnabled(hasReferenceColumn);
    fitMax_->setValue(std::min(10.0, 0.25 * fsHz));
    if (hasReferenceColumn) {
        setMode(Mode::Column);
    } else if (mode() == Mode::Column) {
        setMode(Mode::None);
    }
}

ReferencePanel::Mode ReferencePanel::mode() const {
    return static_cast<Mode>(mode_->currentIndex());
}

void ReferencePanel::setMode(Mode mode) {
    mode_->setCurrentIndex(static_cast<int>(mode));
}

ReferenceChoice ReferencePanel::choice() const {
    switch (mode()) {
    case Mode::Column:
        return {ReferenceSignal::recordingColumn()};
    case Mode::None:
        return {ReferenceSignal::none()};
    case Mode::Constant:
        return {ReferenceSignal::constant(constant_->value())};
    case Mode::Sine:
        return {ReferenceSignal::sine(amplitude_->value(), frequency_->value(),
                                      phase_->value() / kDegPerRad, offset_->value())};
    case Mode::FittedSine:
        return {ReferenceChoice::FittedSine{fitMin_->value(), fitMax_->value()}};
    }
    return {ReferenceSignal::none()};
}

void ReferencePanel::showResolved(const ReferenceSignal& resolved) {
    const auto* sine = resolved.asSine();
    if (mode() != Mode::FittedSine || !sine) {
        fitted_->clear();
        return;
    }
    fitted_->setText(QStringLiteral("fitted: %1 deg/s at %2 Hz, phase %3 deg, offset %4 deg/s")
                         .arg(sine->amplitudeDps, 0, 'g', 6)
                         .arg(sine->frequencyHz, 0, 'g', 6)
                         .arg(sine->phaseRad * kDegPerRad, 0, 'f', 2)
                         .arg(sine->offsetDps, 0, 'g', 4));
}

ReferencePanel::Values ReferencePanel::values() const {
    return {constant_->value(), amplitude_->value(), frequency_->value(), phase_->value(),
            offset_->value(),   fitMin_->value(),    fitMax_->value()};
}

void ReferencePanel::setValues(const Values& values) {
    const std::pair<QDoubleSpinBox*, double> fields[] = {
        {constant_, values.constantDps},  {amplitude_, values.amplitudeDps},
        {frequency_, values.frequencyHz}, {phase_, values.phaseDeg},
        {offset_, values.offsetDps},      {fitMin_, values.fitMinHz},
        {fitMax_, values.fitMaxHz}};
    for (const auto& [box, value] : fields) {
        const QSignalBlocker block(box);
        box->setValue(value);
    }
}

} // namespace vgyro::ui
