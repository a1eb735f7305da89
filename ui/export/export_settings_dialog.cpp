#include "ui/export/export_settings_dialog.hpp"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace vgyro::ui {

namespace {

const QString kWidthKey = QStringLiteral("export/widthMm");
const QString kHeightKey = QStringLiteral("export/heightMm");
const QString kDpiKey = QStringLiteral("export/dpi");

QDoubleSpinBox* millimetres(double value) {
    auto* box = new QDoubleSpinBox;
    box->setRange(1.0, 2000.0);
    box->setDecimals(1);
    box->setSuffix(QStringLiteral(" mm"));
    box->setValue(value);
    return box;
}

} // namespace

ExportSettingsDialog::ExportSettingsDialog(QWidget* parent)
    : QDialog(parent)
    , widthMm_(millimetres(PlotExportSettings{}.widthMm))
    , heightMm_(millimetres(PlotExportSettings{}.heightMm))
    , dpi_(new QSpinBox)
    , pixels_(new QLabel) {
    setWindowTitle(QStringLiteral("Export size"));
    dpi_->setRange(1, 2400);
    dpi_->setSuffix(QStringLiteral(" dpi"));
    dpi_->setValue(PlotExportSettings{}.dpi);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    auto* form = new QFormLayout(this);
    form->addRow(QStringLiteral("width"), widthMm_);
    form->addRow(QStringLiteral("height"), heightMm_);
    form->addRow(QStringLiteral("resolution"), dpi_);
    form->addRow(QStringLiteral("PNG size"), pixels_);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    for (QDoubleSpinBox* box : {widthMm_, heightMm_}) {
        connect(box, &QDoubleSpinBox::valueChanged, this, &ExportSettingsDialog::showPixelSize);
    }
    connect(dpi_, &QSpinBox::valueChanged, this, &ExportSettingsDialog::showPixelSize);
    showPixelSize();
}

PlotExportSettings ExportSettingsDialog::settings() const {
    return {widthMm_->value(), heightMm_->value(), dpi_->value()};
}

void ExportSettingsDialog::setSettings(const PlotExportSettings& settings) {
    widthMm_->setValue(settings.widthMm);
    heightMm_->setValue(settings.heightMm);
    dpi_->setValue(settings.dpi);
}

void ExportSettingsDialog::showPixelSize() {
    const PixelSize size = plotExportPixelSize(settings());
    pixels_->setText(QStringLiteral("%1 x %2 px").arg(size.width).arg(size.height));
}

PlotExportSettings ExportSettingsDialog::remembered() {
    const QSettings stored;
    const PlotExportSettings defaults;
    return {stored.value(kWidthKey, defaults.widthMm).toDouble(),
            stored.value(kHeightKey, defaults.heightMm).toDouble(),
            stored.value(kDpiKey, defaults.dpi).toInt()};
}

std::optional<PlotExportSettings> ExportSettingsDialog::ask(QWidget* parent) {
    ExportSettingsDialog dialog(parent);
    dialog.setSettings(remembered());
    if (dialog.exec() != QDialog::Accepted) {
        return std::nullopt;
    }
    const PlotExportSettings chosen = dialog.settings();
    QSettings stored;
    stored.setValue(kWidthKey, chosen.widthMm);
    stored.setValue(kHeightKey, chosen.heightMm);
    stored.setValue(kDpiKey, chosen.dpi);
    return chosen;
}

} // namespace vgyro::ui
