#include "ui/window/window_settings.hpp"

#include <QScreen>
#include <QSettings>
#include <QString>
#include <QWidget>
#include <stdexcept>

namespace vgyro::ui {

namespace {

const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kStateKey = QStringLiteral("window/state");
const QString kQOmegaKey = QStringLiteral("filter/qOmega");
// The filter options of the last run: initial state ("zero" or "first") and P0 [(deg/s)^2].
const QString kInitialStateKey = QStringLiteral("filter/initialState");
const QString kP0BiasKey = QStringLiteral("filter/p0BiasDps2");
const QString kP0RateKey = QStringLiteral("filter/p0RateDps2");

} // namespace

QSize firstStartSize(const QSize& availablePx) {
    constexpr double kShareOfScreen = 0.85;
    const QSize share(static_cast<int>(kShareOfScreen * availablePx.width()),
                      static_cast<int>(kShareOfScreen * availablePx.height()));
    return share.expandedTo(QSize(1024, 640)).boundedTo(QSize(1600, 1000)).boundedTo(availablePx);
}

void restoreWindowGeometry(QWidget& window, const QByteArray& geometry) {
    if (!window.restoreGeometry(geometry) && window.screen() != nullptr) {
        window.resize(firstStartSize(window.screen()->availableGeometry().size()));
    }
}

WindowSettings WindowSettings::load() {
    const QSettings settings;
    WindowSettings stored;
    stored.geometry = settings.value(kGeometryKey).toByteArray();
    stored.state = settings.value(kStateKey).toByteArray();
    stored.qOmega = settings.value(kQOmegaKey, stored.qOmega).toDouble();
    FilterOptions options;
    if (settings.value(kInitialStateKey).toString() == QLatin1String("zero")) {
        options.initialState = InitialStateMode::Zero;
    }
    options.initialBiasVarianceDps2 =
        settings.value(kP0BiasKey, options.initialBiasVarianceDps2).toDouble();
    options.initialRateVarianceDps2 =
        settings.value(kP0RateKey, options.initialRateVarianceDps2).toDouble();
    try {
        validate(options);
        stored.filterOptions = options;
    } catch (const std::invalid_argument&) {
        // Edited by hand: keep the defaults.
    }
    return stored;
}

void WindowSettings::save() const {
    QSettings settings;
    settings.setValue(kGeometryKey, geometry);
    settings.setValue(kStateKey, state);
    settings.setValue(kQOmegaKey, qOmega);
    settings.setValue(kInitialStateKey, filterOptions.initialState == InitialStateMode::Zero
                                            ? QStringLiteral("zero")
                                            : QStringLiteral("first"));
    settings.setValue(kP0BiasKey, filterOptions.initialBiasVarianceDps2);
    settings.setValue(kP0RateKey, filterOptions.initialRateVarianceDps2);
}

} // namespace vgyro::ui
