#pragma once
// What the main window keeps between runs with QSettings: its geometry and dock layout, the
// last q_omega and the last filter options (initial state, P0).

#include "core/filters/filter_options.hpp"

#include <QByteArray>

namespace vgyro::ui {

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
