#pragma once
// Asks for the page size [mm] and resolution [dpi] of a plot export, showing the pixel size a
// PNG will have; the last choice is remembered (QSettings).

#include "ui/export/plot_export.hpp"

#include <QDialog>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace vgyro::ui {

class ExportSettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit ExportSettingsDialog(QWidget* parent = nullptr);

    PlotExportSettings settings() const;
    void setSettings(const PlotExportSettings& settings);

    // The remembered settings (the defaults the first time).
    static PlotExportSettings remembered();
    // Shows the dialog; the accepted settings (remembered for next time), or nothing.
    static std::optional<PlotExportSettings> ask(QWidget* parent);

private:
    void showPixelSize();

    QDoubleSpinBox* widthMm_;
    QDoubleSpinBox* heightMm_;
    QSpinBox* dpi_;
    QLabel* pixels_;
};

} // namespace vgyro::ui
