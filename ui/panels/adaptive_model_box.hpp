#pragma once
// The adaptive direct model's switch and parameters (docs/adaptive-model.md): a checkable
// group "adaptive model" with the q_omega bank's range, its models per decade and the
// expected motion changes per second. The parameters are kept while the model is off, so a
// session stores them either way.

#include "core/filters/adaptive_direct_filter.hpp"
#include "ui/panels/adaptive_limits.hpp"

#include <QGroupBox>
#include <optional>

class QDoubleSpinBox;
class QSpinBox;

namespace vgyro::ui {

class LogSpinBox;

class AdaptiveModelBox : public QGroupBox {
    Q_OBJECT
public:
    explicit AdaptiveModelBox(QWidget* parent = nullptr);

    // The editors' ranges.
    static constexpr double kMinBankQOmega = adaptive_limits::kMinBankQOmega; // [deg/h]
    static constexpr double kMaxBankQOmega = adaptive_limits::kMaxBankQOmega; // [deg/h]
    static constexpr int kMaxModelsPerDecade = adaptive_limits::kMaxModelsPerDecade;

    bool enabled() const;
    AdaptiveOptions options() const;
    // The options when the model is on, none when it is off: what a fusion request takes.
    std::optional<AdaptiveOptions> choice() const;
    // Without emitting changed. Throws std::invalid_argument for invalid options.
    void setChoice(bool enabled, const AdaptiveOptions& options);

signals:
    // The switch or a valid set of parameters changed.
    void changed();

private:
    void onEdited();

    LogSpinBox* minQOmega_;
    LogSpinBox* maxQOmega_;
    QSpinBox* perDecade_;
    QDoubleSpinBox* switchRate_;
};

} // namespace vgyro::ui
