#include "ui/main_window.hpp"

#include "ui/controllers/live_controller.hpp"
#include "ui/controllers/offline_controller.hpp"
#include "ui/export/export_actions.hpp"
#include "ui/export/export_notice.hpp"
#include "ui/live/live_source_panel.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/session/session.hpp"
#include "ui/source/recent_files.hpp"
#include "ui/source/source_opener.hpp"
#include "ui/views/allan_view.hpp"
#include "ui/views/sweep_dialog.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"
#include "ui/views/tuning_view.hpp"
#include "ui/window/dock_column.hpp"
#include "ui/window/main_menus.hpp"
#include "ui/window/plot_tabs.hpp"
#include "ui/window/source_toolbar.hpp"
#include "ui/window/warning_box.hpp"
#include "ui/window/window_session.hpp"
#include "ui/window/window_settings.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QTimer>

namespace vgyro::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
    , arrayPanel_(new ArrayModelPanel)
    , filterPanel_(new FilterPanel)
    , referencePanel_(new ReferencePanel)
    , livePanel_(new LiveSourcePanel)
    , plots_(new PlotTabs)
    , statusSource_(new QLabel(QStringLiteral("no data")))
    , statusFrames_(new QLabel)
    , statusRun_(new QLabel)
    , exportNotice_(new ExportNotice)
    , opener_(new SourceOpener(this)) {
    setWindowTitle(QStringLiteral("vgyro - virtual gyroscope"));
    setCentralWidget(plots_);
    auto* liveWindow = new QDoubleSpinBox;
    liveWindow->setObjectName(QStringLiteral("liveWindow"));
    const FlowViews views{arrayPanel_,   filterPanel_,      referencePanel_,          timeView(),
                          bodePlot(),    statisticsModel(), plots_->statisticsSpan(), statusSource_,
                          statusFrames_, statusRun_};
    offline_ = new OfflineController(views, this);
    live_ = new LiveController(views, liveWindow, this);
    flow_ = offline_;
    exports_ = new ExportActions(
        this, [this]() -> const FusionFlow& { return *flow_; },
        [this] { return plots_->namedPlots(); }, [this] { return plots_->currentPlot(); });
    createDocks(liveWindow);
    createMenus();
    statusBar()->addWidget(statusSource_, 1);
    statusBar()->addWidget(exportNotice_);
    statusBar()->addPermanentWidget(statusFrames_);
    statusBar()->addPermanentWidget(statusRun_);
    restoreSettings();
    connectFlows();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks(QDoubleSpinBox* liveWindow) {
    DockColumn column = createDockColumn(
        *this, {filterPanel_, referencePanel_, arrayPanel_, livePanel_, liveWindow});
    defaultDockSizes_ = std::move(column.defaultSizes);
    auto* showLive = new QAction(this);
    connect(showLive, &QAction::triggered, this, [dock = column.live] {
        dock->show();
        dock->raise();
    });
    sourceBar_ = new SourceToolBar(showLive, this);
    addToolBar(Qt::TopToolBarArea, sourceBar_);
}

void MainWindow::connectFlows() {
    // Every panel change goes to the active flow; the flows show their own results.
    connect(filterPanel_, &FilterPanel::qOmegaChanged, this, [this](double qOmega) {
        flow_->tuningChanged();
        tuningView()->setCurrentQOmega(qOmega);
    });
    connect(filterPanel_->adaptiveModel(), &AdaptiveModelBox::changed, this,
            [this] { flow_->tuningChanged(); });
    connect(referencePanel_, &ReferencePanel::changed, this, [this] { flow_->tuningChanged(); });
    connect(arrayPanel_, &ArrayModelPanel::changed, this, [this] { flow_->modelChanged(); });
    connect(timeView(), &TimeSeriesView::timeRangeChanged, this,
            [this](double t0S, double t1S) { flow_->timeRangeChanged(t0S, t1S); });
    connect(livePanel_, &LiveSourcePanel::sourceConnected, this, &MainWindow::startLive);
    connect(livePanel_, &LiveSourcePanel::sourceDisconnected, this, &MainWindow::stopLive);
    // The flow whose picture is on screen is the active one: a stopped stream's last frame
    // stays (and exports) until a recording is loaded.
    connect(live_, &LiveController::started, this, [this] {
        flow_ = live_;
        setWindowTitle(QStringLiteral("vgyro - live: %1").arg(live_->sourceTitle()));
    });
    connect(live_, &LiveController::statisticsShown, this, &MainWindow::liveStatisticsShown);
    connect(offline_, &OfflineController::resultShown, this, [this] {
        if (plots_->showsAllan()) {
            computeAllan();
        }
        if (plots_->showsTuning()) {
            tuningView()->follow(offline_->lastResult());
        }
        emit resultShown();
    });
    connect(offline_, &OfflineController::sourceLoaded, this, [this] {
        const LoadedSource& source = *offline_->source();
        if (source.origin.kind == SourceOrigin::Kind::File) {
            recentFiles_->add(source.origin.filePath);
        }
        setWindowTitle(QStringLiteral("vgyro - %1").arg(source.title));
        flow_ = offline_;
        if (plots_->showsAllan()) {
            computeAllan();
        }
        emit sourceLoaded();
    });
    connect(offline_, &OfflineController::loadFailed, this, [this](const QString& message) {
        showError(QStringLiteral("Cannot load the data"), message);
        emit loadFailed(message);
    });
    connect(offline_, &OfflineController::problem, this, &MainWindow::showError);
    connect(exports_, &ExportActions::written, exportNotice_, &ExportNotice::showWritten);
    connect(exports_, &ExportActions::failed, this, &MainWindow::showError);
    connect(sourceBar_, &SourceToolBar::openFileRequested, opener_, &SourceOpener::chooseFile);
    connect(opener_, &SourceOpener::fileChosen, this,
            [this](const QString& path, const std::optional<ColumnMapping>& mapping) {
                loadOffline({SourceOrigin::Kind::File, path, mapping, {}, 0}, path, std::nullopt);
            });
    connect(opener_, &SourceOpener::sessionChosen, this, &MainWindow::openSession);
    connect(opener_, &SourceOpener::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 5000); });
    connect(opener_, &SourceOpener::failed, this,
            [this](const QString& title, const QString& text) {
                showError(title, text);
                emit loadFailed(text);
            });
    connect(sourceBar_, &SourceToolBar::columnMappingRequested, this,
            &MainWindow::editColumnMapping);
    connect(sourceBar_, &SourceToolBar::simulateRequested, this, &MainWindow::simulate);
    connect(allanView(), &AllanView::applyRequested, this,
            [this](const auto& arw, const auto& rrw, const auto& correlation) {
                try {
                    arrayPanel_->applyFit(arw, rrw, correlation);
                } catch (const std::invalid_argument& error) {
                    showError(QStringLiteral("Cannot apply the fit"),
                              QString::fromUtf8(error.what()));
                }
            });
    // The Allan curves cost a second on long records: computed when the tab is looked at.
    connect(plots_, &PlotTabs::allanShown, this, &MainWindow::computeAllan);
    // So is the tuning (seconds on long records), over the zoomed span of the offline data.
    connect(plots_, &PlotTabs::tuningShown, this,
            [this] { tuningView()->follow(offline_->lastResult()); });
    connect(tuningView(), &TuningView::qOmegaChosen, filterPanel_, &FilterPanel::chooseQOmega);
    connect(tuningView(), &TuningView::computed, this,
            [this] { offline_->setStatisticsNote(tuningView()->note()); });
}

void MainWindow::createMenus() {
    MenuTargets targets;
    targets.opener = opener_;
    targets.exports = exports_;
    targets.live = live_;
    targets.filter = filterPanel_;
    targets.editColumnMapping = [this] { editColumnMapping(); };
    targets.simulate = [this](const QString& preset) { simulate(preset, sourceBar_->seed()); };
    targets.saveSession = [this] { chooseSessionToSave(); };
    targets.showSweep = [this] { showSweepDialog(); };
    targets.resetZoom = [this] {
        timeView()->resetZoom();
        bodePlot()->resetZoom();
    };
    targets.tabs = plots_->tabs();
    targets.showTab = [this](QWidget* tab) { plots_->showTab(tab); };
    const QList<QDockWidget*> docks = findChildren<QDockWidget*>();
    targets.docks = {docks.begin(), docks.end()};
    targets.window = this;
    recentFiles_ = new RecentFiles(buildMainMenus(*menuBar(), targets), this);
    connect(recentFiles_, &RecentFiles::chosen, this, &MainWindow::openFile);
}

// ------------------------------------------------------------------------------ sources

const std::optional<LoadedSource>& MainWindow::source() const {
    return offline_->source();
}

FusionResultPtr MainWindow::lastResult() const {
    return flow_->lastResult();
}

bool MainWindow::showTab(const QString& name) {
    return plots_->showTab(name);
}

std::vector<std::pair<QString, QwtPlot*>> MainWindow::namedPlots() const {
    return plots_->namedPlots();
}

TimeSeriesView* MainWindow::timeView() const {
    return plots_->timeView();
}

BodePlot* MainWindow::bodePlot() const {
    return plots_->bodePlot();
}

AllanView* MainWindow::allanView() const {
    return plots_->allanView();
}

TuningView* MainWindow::tuningView() const {
    return plots_->tuningView();
}

TableModel* MainWindow::statisticsModel() const {
    return plots_->statisticsModel();
}

bool MainWindow::isBusy() const {
    return offline_->isBusy();
}

std::uint64_t MainWindow::fusionRunCount() const {
    return offline_->fusionRunCount();
}

bool MainWindow::isLive() const {
    return live_->isRunning();
}

const LiveFusion* MainWindow::liveFusion() const {
    return live_->fusion();
}

void MainWindow::startLive(std::shared_ptr<LiveSource> source) {
    live_->start(std::move(source));
}

void MainWindow::stopLive() {
    live_->stop();
}

void MainWindow::loadOffline(const SourceOrigin& origin, const QString& what,
                             std::optional<Session> session) {
    live_->stop(); // a recording chosen while streaming replaces the stream
    offline_->load(origin, what, std::move(session));
}

void MainWindow::openFile(const QString& path) {
    opener_->openFile(path);
}

void MainWindow::openFileAskingMapping(const QString& path) {
    opener_->openFileAskingMapping(path);
}

void MainWindow::editColumnMapping() {
    opener_->editColumnMapping(source() ? source()->origin.mapping : std::nullopt,
                               source() ? source()->origin.filePath : QString());
}

void MainWindow::simulate(const QString& scenarioName, std::uint64_t seed) {
    loadOffline({SourceOrigin::Kind::Simulation, {}, std::nullopt, scenarioName, seed},
                scenarioName, std::nullopt);
}

// ----------------------------------------------------------------------------- sessions

Session MainWindow::session() const {
    // Without a recording, or while streaming, a live-only session.
    const bool recorded = source() && !isLive();
    return gatherSession(sessionParts(), recorded ? std::optional(source()->origin) : std::nullopt,
                         offline_->viewedSpan().has_value());
}

WindowSessionParts MainWindow::sessionParts() const {
    return {arrayPanel_, filterPanel_, referencePanel_, livePanel_, live_, timeView()};
}

void MainWindow::saveSession(const QString& path) const {
    // Without data it is a live-only session: the live settings and the model, no source.
    writeSessionFile(path, session());
}

void MainWindow::openSession(const QString& path) {
    Session session;
    try {
        session = readSessionFile(path);
    } catch (const JsonFieldError& error) {
        showError(QStringLiteral("Cannot open the session"), QString::fromUtf8(error.what()));
        emit loadFailed(QString::fromUtf8(error.what()));
        return;
    }
    applyLiveSettings(sessionParts(), session);
    if (session.origin) {
        loadOffline(*session.origin, QFileInfo(path).fileName(), session);
        return;
    }
    applyLiveOnlySession(sessionParts(), session);
    statusBar()->showMessage(
        QStringLiteral("live session %1: Connect in the Source panel's live tab to start")
            .arg(QFileInfo(path).fileName()),
        8000);
}

// ------------------------------------------------------------------------- views, exports

void MainWindow::computeAllan() {
    // The channel curves need no filter: they start while a new recording's filters run.
    if (flow_ == offline_ && offline_->source() && !offline_->lastResult()) {
        allanView()->prepare(offline_->source()->recording);
    }
    allanView()->follow(lastResult());
}

void MainWindow::writeReport(const QString& folder) const {
    exports_->writeReport(folder);
}

void MainWindow::showSweepDialog() {
    const FusionResultPtr result = lastResult();
    if (!result) {
        showError(QStringLiteral("No data"), QStringLiteral("Open or simulate a recording first."));
        return;
    }
    auto* dialog = new SweepDialog(result->request, flow_->sourceTitle(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

// ---------------------------------------------------------------------------- dialogs

void MainWindow::showError(const QString& title, const QString& text) {
    openWarning(this, title, text);
}

void MainWindow::chooseSessionToSave() {
    const QString path = opener_->chooseSessionToSave();
    if (path.isEmpty()) {
        return;
    }
    try {
        saveSession(path);
        statusBar()->showMessage(QStringLiteral("session saved to %1").arg(path), 5000);
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot save the session"), QString::fromUtf8(error.what()));
    }
}

// --------------------------------------------------------------------- settings, closing

void MainWindow::restoreSettings() {
    const WindowSettings settings = WindowSettings::load();
    restoreWindowGeometry(*this, settings.geometry);
    if (restoreState(settings.state)) {
        defaultDockSizes_ = nullptr; // the user's own layout
    }
    filterPanel_->setQOmega(settings.qOmega);
    arrayPanel_->setFilterOptions(settings.filterOptions);
}

void MainWindow::saveSettings() const {
    WindowSettings{saveGeometry(), saveState(), filterPanel_->qOmega(),
                   arrayPanel_->filterOptions()}
        .save();
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (defaultDockSizes_) {
        // Once the window has its size: before that, the docks would share its growth.
        QTimer::singleShot(0, this, std::exchange(defaultDockSizes_, nullptr));
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    offline_->cancelLoad();
    stopLive();
    event->accept();
}

} // namespace vgyro::ui
