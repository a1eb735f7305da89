#pragma once
// The virtual gyroscope's main window: the source, array model, filter and reference panels
// in docks, the time plots, the Bode plot and the statistics table. It wires panels to the
// fusion worker and results to the views; the work itself happens in those classes.

#include "ui/fusion/fusion_request.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/source/loaded_source.hpp"

#include <QMainWindow>
#include <QPointer>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QTabWidget;
class QTableView;
class QwtPlot;

namespace vgyro::ui {

class AllanView;
class LiveFusion;
class LiveSource;
class LiveSourcePanel;
struct LiveShape;
class ArrayModelPanel;
class BodePlot;
class FilterPanel;
class FusionController;
class ReferencePanel;
class SourcePanel;
class TableModel;
class TimeSeriesView;
struct Session;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loading runs in the background; the picture updates when it is done. A failed load
    // shows the error in a dialog and keeps the previous data.
    // The file is read with the column mapping remembered for its layout, if any, else as
    // the readers detect it.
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

    // What the window shows now, for tests, the screenshot mode and exports.
    const std::optional<LoadedSource>& source() const { return source_; }
    FusionResultPtr lastResult() const { return lastResult_; }
    bool isBusy() const; // loading or filtering
    // True while a live source (serial port or replay) feeds the window.
    bool isLive() const { return live_ != nullptr; }
    // The live filters while live, else null.
    const LiveFusion* liveFusion() const { return live_.get(); }
    LiveSourcePanel* livePanel() const { return livePanel_; }
    // Starts live mode on a source (what the live panel's Connect does).
    void startLive(std::shared_ptr<LiveSource> source);
    void stopLive();
    FilterPanel* filterPanel() const { return filterPanel_; }
    ArrayModelPanel* arrayPanel() const { return arrayPanel_; }
    ReferencePanel* referencePanel() const { return referencePanel_; }
    TimeSeriesView* timeView() const { return timeView_; }
    BodePlot* bodePlot() const { return bodePlot_; }
    AllanView* allanView() const { return allanView_; }
    // Computes the Allan tab for the current data and parameters (also from the menu).
    void computeAllan();
    // Shows the tab "time", "bode" or "allan"; false for another name.
    bool showTab(const QString& name);
    TableModel* statisticsModel() const { return statisticsModel_; }
    // Every plot with a file-name stem ("raw", "fused", "errors", "bode").
    std::vector<std::pair<QString, QwtPlot*>> namedPlots() const;
    Session session() const;

    // Writes every plot (PNG and SVG), the statistics (CSV and Markdown), the fused series
    // (CSV) and an index.md that shows them into `folder`. Throws std::runtime_error.
    void writeReport(const QString& folder) const;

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
    void createDocks();
    void createMenus();
    void createStatusBar();
    void startLoad(const std::function<LoadOutcome(LoadProgress*)>& load, const QString& what);
    void applySource(LoadedSource source, const Session* session);
    void requestFusion();
    void onDataParametersChanged();
    void onTimeRangeChanged(double t0S, double t1S);
    void showResult(const FusionResultPtr& result);
    void showError(const QString& title, const QString& text);
    void addRecentFile(const QString& path);
    void updateRecentMenu();
    void loadFile(const QString& path, const std::optional<ColumnMapping>& mapping);
    void askColumnMapping(const QString& path);

    // Menu actions.
    void chooseFile();
    void chooseSessionToOpen();
    void chooseSessionToSave();
    void exportCurrentPlot();
    void exportAllPlots();
    void exportStatistics();
    void exportFusedSeries();
    void chooseReportFolder();
    void showSweepDialog();
    void onLiveShape(const LiveShape& shape);
    void configureLive();
    void showLiveFrame();
    void showLiveStatistics(const FusionResultPtr& result);
    void applyNoise(const std::vector<double>& arwDegPerSqrtHour,
                    const std::vector<std::optional<double>>& rrwDegPerHourPerSqrtHour,
                    const std::optional<Eigen::MatrixXd>& correlation);

    FusionController* fusion_;
    SourcePanel* sourcePanel_;
    ArrayModelPanel* arrayPanel_;
    FilterPanel* filterPanel_;
    ReferencePanel* referencePanel_;
    QTabWidget* tabs_;
    TimeSeriesView* timeView_;
    BodePlot* bodePlot_;
    AllanView* allanView_;
    QTableView* statisticsView_;
    TableModel* statisticsModel_;
    QLabel* statisticsSpanLabel_;
    QLabel* statusSource_;
    QLabel* statusFrames_;
    QLabel* statusRun_;
    QMenu* recentMenu_;
    LiveSourcePanel* livePanel_;
    QDoubleSpinBox* liveWindow_;
    std::unique_ptr<LiveFusion> live_;

    std::optional<LoadedSource> source_;
    QString mappingFile_; // the last file opened or tried, for File > Column mapping
    std::shared_ptr<LoadProgress> loadProgress_; // of the running load, if any
    std::uint64_t dataRevision_ = 0;
    std::optional<SampleSpan> statisticsSpan_;
    FusionResultPtr lastResult_;
    // The data revision and q_omega the Allan tab shows, to recompute only when they change.
    std::optional<std::pair<std::uint64_t, double>> allanShows_;
    std::optional<TimeRange> pendingView_; // from a session, applied after the first result
    // Sizes the dock column on the first show, unless a saved layout was restored.
    std::function<void()> defaultDockSizes_;
};

} // namespace vgyro::ui
