#pragma once
// The main window's menus and their shortcuts, in one place (docs/guide.md lists them).

#include <QString>
#include <QtGlobal>
#include <functional>
#include <vector>

class QDockWidget;
class QMenu;
class QMenuBar;
class QWidget;

namespace vgyro::ui {

class ExportActions;
class FilterPanel;
class LiveController;
class SourceOpener;

// What the menu entries act on.
struct MenuTargets {
    SourceOpener* opener = nullptr;
    ExportActions* exports = nullptr;
    LiveController* live = nullptr;
    FilterPanel* filter = nullptr;
    std::function<void()> editColumnMapping;
    std::function<void(const QString& preset)> simulate;
    std::function<void()> saveSession;
    std::function<void()> showSweep;
    std::function<void()> resetZoom;
    // The tabs in their order (time, Bode, Allan), for Ctrl+1, 2, 3.
    std::vector<std::pair<QString, QWidget*>> tabs;
    std::function<void(QWidget* tab)> showTab;
    std::vector<QDockWidget*> docks;
    QWidget* window = nullptr; // closed by Quit, the parent of About
};

// Fills the bar; returns the File > Open recent menu (for RecentFiles).
QMenu* buildMainMenus(QMenuBar& bar, const MenuTargets& targets);

} // namespace vgyro::ui
