#pragma once
// What the true rate is: the data's reference column, a constant, a sinusoid (given or
// fitted to the data), or none (then there are no error plots and no error statistics).

#include "core/pipeline/fusion_result.hpp"
#include "ui/panels/reference_settings.hpp"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QStackedWidget;

namespace vgyro::ui {

class ReferencePanel : public QWidget {
    Q_OBJECT
public:
    using Mode = ReferenceMode;

    explicit ReferencePanel(QWidget* parent = nullptr);

    // A new source: whether it has a reference column, and its sample rate (for the fit's
    // default frequency range). Picks the column when there is one.
    void setSource(bool hasReferenceColumn, double fsHz);
    Mode mode() const;
    void setMode(Mode mode);
    ReferenceChoice choice() const;
    // The sinusoid the worker fitted, shown under the fit's range.
    void showResolved(const ReferenceSignal& resolved);

    using Values = ReferenceValues;
    Values values() const;
    void setValues(const Values& values);

    static QString modeName(Mode mode) { return referenceModeName(mode); }
    // Throws std::invalid_argument for an unknown name.
    static Mode modeFromName(const QString& name) { return referenceModeFromName(name); }

signals:
    void changed();

private:
    void showFields(int index);
    QComboBox* mode_;
    QStackedWidget* fields_;
    QDoubleSpinBox* constant_;
    QDoubleSpinBox* amplitude_;
    QDoubleSpinBox* frequency_;
    QDoubleSpinBox* phase_;
    QDoubleSpinBox* offset_;
    QDoubleSpinBox* fitMin_;
    QDoubleSpinBox* fitMax_;
    QLabel* fitted_;
};

} // namespace vgyro::ui
