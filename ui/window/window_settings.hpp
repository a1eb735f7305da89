#pragma once
// What the main window keeps between runs with QSettings: its geometry and dock layout, the
// last q_omega and the last filter options (initial state, P0).

#include "core/filters/filter_options.hpp"

#include <QByteArray>
#include <QSize>

class QWidget;

namespace vgyro::ui {

// The size a window opens at without a stored geometry: 85 % of the screen's available area,
// at least 1024 x 640 and at most 1600 x 1000, never beyond that area (Qt's own default, 2/3
// of the screen, is 853 x 480 on a 1280 x 720 laptop).
QSize firstStartSize(const QSize& availablePx);
// The stored geometry, or firstStartSize of the window's screen where there is none (a first
// start, or a settings file edited by hand).
void restoreWindowGeometry(QWidget& window, const QByteArray& geometry);

struct WindowSettings {
    QByteArray geometry;
    QByteArray state;    // the docks
    double qOmega = 1e4; // [deg/h]
    FilterOptions filterOptions;

    // The stored values; defaults for what is missing or invalid (a settings file edited by
    // hand).
    static WindowSettings load();
    void save() const;
};

} // namespace vgyro::ui
