#pragma once
// The dock column on the left of the main window: the filter and the reference panels always
// in view, the source and the array model as tabs below them, so the plots and the table get
// the window's width. Each panel sits at the top of a scroll area, spare height below it.

#include <functional>

class QMainWindow;
class QWidget;

namespace vgyro::ui {

struct DockPanels {
    QWidget* filter = nullptr;
    QWidget* reference = nullptr;
    QWidget* source = nullptr;
    QWidget* array = nullptr;
};

// Adds the docks to the window; returns what sizes them once the window has its size (the
// column as wide as its panels need, at most a third of the window; the filter and the
// reference as tall as theirs, the tabs get the rest).
std::function<void()> createDockColumn(QMainWindow& window, const DockPanels& panels);

} // namespace vgyro::ui
