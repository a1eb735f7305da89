#pragma once
// The dock column on the left of the main window: the filter and the reference panels always
// in view, the array model and the live connection as tabs below them, so the plots and the
// table get the window's width. Each panel sits at the top of a scroll area that scrolls
// only vertically: the panels wrap their rows to the column's width instead.

#include <functional>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace vgyro::ui {

struct DockPanels {
    QWidget* filter = nullptr;
    QWidget* reference = nullptr;
    QWidget* array = nullptr;
    QWidget* live = nullptr;
    QWidget* liveWindow = nullptr; // the live plot's window length, a row below the live panel
};

struct DockColumn {
    QDockWidget* live = nullptr;
    // Sizes the docks once the window has its size: the column as wide as its panels need,
    // at most a third of the window; the filter and the reference as tall as theirs, the
    // tabs get the rest.
    std::function<void()> defaultSizes;
};

DockColumn createDockColumn(QMainWindow& window, const DockPanels& panels);

} // namespace vgyro::ui
