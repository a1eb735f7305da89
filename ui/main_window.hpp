#pragma once
// The virtual gyroscope's main window. It composes: the source toolbar, the panels in one dock
// column, the time, Bode, Allan and tuning tabs with the statistics table below, the menus,
// the status bar with the export notice; the offline and the live controllers own their
// flows, and every panel change goes to whichever of them is active.

#include "core/pipeline/fusion_result.hpp"
#include "ui/source/loaded_source.hpp"

#include <QMainWindow>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QMenu;
class QwtPlot;

namespace vgyro::ui {

class AllanView;
class TuningView;
class ArrayModelPanel;
class BodePlot;
class ExportActions;
class ExportNotice;
class FilterPanel;
class FusionFlow;
class LiveController;
class LiveFusion;
class LiveSource;
class LiveSourcePanel;
class OfflineController;
class PlotTabs;
class RecentFiles;
class ReferencePanel;
class SourceOpener;
class SourceToolBar;
class TableModel;
class TimeSeriesView;
struct Session;
struct WindowSessionParts;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loading runs in the background; the picture updates when it is done. A failed load
    // shows the error in a dialog and keeps the previous data. The file is read with the
    // column mapping remembered for its layout, if any, else as the readers detect it.
    void openFile(const QString& path);
    // What File > Open does with the chosen file: openFile when a mapping is remembered for
    // its layout, else the column-mapping dialog, filled in by detection, asks first.
    void openFileAskingMapping(const QString& path);
    // File > Column mapping: the dialog for the last file opened, then reloads it.
    void editColumnMapping();
    void simulate(const QString& scenarioName, std::uint64_t seed);
    // Restores a session file's source, parameters and view; errors as for openFile.
    void openSession(const QString& path);
    // Throws std::runtime_error naming the file when it cannot be written.
    void saveSession(const QString& path) const;
    Session session() const;

    // What the window shows now, for tests, the screenshot mode and exports.
    const std::optional<LoadedSource>& source() const;
    FusionResultPtr lastResult() const;
    bool isBusy() const; // loading or filtering
    // Offline requests the fusion worker has started to compute, for tests and benchmarks.
    std::uint64_t fusionRunCount() const;
    // True while a live source (serial port or replay) feeds the window.
    bool isLive() const;
    // The live filters while live, else null.
    const LiveFusion* liveFusion() const;
    // Starts live mode on a source (what the live panel's Connect does).
    void startLive(std::shared_ptr<LiveSource> source);
    void stopLive();

    LiveSourcePanel* livePanel() const { return livePanel_; }
    FilterPanel* filterPanel() const { return filterPanel_; }
    ArrayModelPanel* arrayPanel() const { return arrayPanel_; }
    ReferencePanel* referencePanel() const { return referencePanel_; }
    TimeSeriesView* timeView() const;
    BodePlot* bodePlot() const;
    AllanView* allanView() const;
    TuningView* tuningView() const;
    TableModel* statisticsModel() const;
    // Computes the Allan tab for the current data and parameters (also from the menu).
    void computeAllan();
    // Shows the tab "time", "bode", "allan" or "tuning"; false for another name.
    bool showTab(const QString& name);
    // Every plot with a file-name stem ("raw", "fused", "errors", "bode", "allan").
    std::vector<std::pair<QString, QwtPlot*>> namedPlots() const;
    // See ExportActions::writeReport.
    void writeReport(const QString& folder) const;
    ExportActions* exports() const { return exports_; }
    // Where the last export went, in the status bar.
    ExportNotice* exportNotice() const { return exportNotice_; }

signals:
    // A new source is shown (its raw channels), or a load failed.
    void sourceLoaded();
    void loadFailed(const QString& message);
    // A fusion result is on screen.
    void resultShown();
    // A live statistics table is on screen (about once a second while live).
    void liveStatisticsShown();

protected:
    void showEvent(QShowEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void createDocks(QDoubleSpinBox* liveWindow);
    void createMenus();
    void connectFlows();
    void restoreSettings();
    void saveSettings() const;
    void showError(const QString& title, const QString& text);
    WindowSessionParts sessionParts() const;
    void loadOffline(const SourceOrigin& origin, const QString& what,
                     std::optional<Session> session);
    void chooseSessionToSave();
    void showSweepDialog();

    ArrayModelPanel* arrayPanel_;
    FilterPanel* filterPanel_;
    ReferencePanel* referencePanel_;
    LiveSourcePanel* livePanel_;
    PlotTabs* plots_;
    QLabel* statusSource_;
    QLabel* statusFrames_;
    QLabel* statusRun_;
    ExportNotice* exportNotice_;
    SourceOpener* opener_;
    OfflineController* offline_ = nullptr;
    LiveController* live_ = nullptr;
    FusionFlow* flow_ = nullptr; // the active one of the two
    ExportActions* exports_ = nullptr;
    SourceToolBar* sourceBar_ = nullptr;
    RecentFiles* recentFiles_ = nullptr;
    // Sizes the dock column on the first show, unless a saved layout was restored.
    std::function<void()> defaultDockSizes_;
};

} // namespace vgyro::ui
