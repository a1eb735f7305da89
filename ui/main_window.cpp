#include "ui/main_window.hpp"

#include "core/analysis/statistics.hpp"
#include "core/io/atomic_file.hpp"
#include "core/sim/scenarios.hpp"
#include "ui/export/export_settings_dialog.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/export/result_export.hpp"
#include "ui/fusion/fusion_computation.hpp"
#include "ui/fusion/fusion_worker.hpp"
#include "ui/fusion/live_fusion.hpp"
#include "ui/live/live_source_panel.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/panels/source_panel.hpp"
#include "ui/plots/allan_plot.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/session/session.hpp"
#include "ui/source/column_mapping_dialog.hpp"
#include "ui/source/file_layout.hpp"
#include "ui/views/allan_view.hpp"
#include "ui/views/sweep_dialog.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <qwt_text.h>
#include <sstream>

namespace vgyro::ui {

namespace {

constexpr int kMaxRecentFiles = 8;
const QString kRecentFilesKey = QStringLiteral("recentFiles");
const QString kLastDirectoryKey = QStringLiteral("lastDirectory");
const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kStateKey = QStringLiteral("window/state");
const QString kQOmegaKey = QStringLiteral("filter/qOmega");
// The filter options of the last run: initial state ("zero" or "first") and P0 [(deg/s)^2].
const QString kInitialStateKey = QStringLiteral("filter/initialState");
const QString kP0BiasKey = QStringLiteral("filter/p0BiasDps2");
const QString kP0RateKey = QStringLiteral("filter/p0RateDps2");

const char* const kDataFileFilter =
    "Recordings (*.csv *.tsv *.txt *.dat *.mat);;CSV/TSV/text (*.csv *.tsv *.txt *.dat);;"
    "MATLAB (*.mat);;All files (*)";
const char* const kSessionFilter = "vgyro session (*.vgyro.json *.json)";

QDockWidget* dock(QMainWindow& window, const QString& title, const QString& objectName,
                  QWidget* content, Qt::DockWidgetArea area) {
    // The panel at the top, spare height below it rather than between its rows.
    auto* holder = new QWidget;
    auto* layout = new QVBoxLayout(holder);
    layout->addWidget(content);
    layout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setWidget(holder);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* d = new QDockWidget(title, &window);
    d->setObjectName(objectName);
    d->setWidget(scroll);
    window.addDockWidget(area, d);
    return d;
}

// The height at which a dock made by dock() shows all of its panel.
int fullHeight(const QDockWidget& dock) {
    const auto* scroll = static_cast<const QScrollArea*>(dock.widget());
    return dock.height() - scroll->viewport()->height() + scroll->widget()->sizeHint().height();
}

QString describeSource(const LoadedSource& source) {
    const Recording& r = *source.recording;
    return QStringLiteral("%1: %2 gyros, %3 samples at %4 Hz (%5 s)")
        .arg(source.title)
        .arg(r.gyroCount())
        .arg(r.sampleCount())
        .arg(r.fsHz, 0, 'g', 6)
        .arg(r.durationS(), 0, 'g', 6);
}

QColor bodeColor(const BodeSeries& series) {
    return PlotStyle::roleColor(series.qOmega ? SeriesRole::Direct : SeriesRole::Differencing);
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
    , fusion_(new FusionController(this))
    , sourcePanel_(new SourcePanel)
    , arrayPanel_(new ArrayModelPanel)
    , filterPanel_(new FilterPanel)
    , referencePanel_(new ReferencePanel)
    , tabs_(new QTabWidget)
    , timeView_(new TimeSeriesView)
    , bodePlot_(new BodePlot)
    , allanView_(new AllanView)
    , statisticsView_(new QTableView)
    , statisticsModel_(new TableModel(this))
    , statisticsSpanLabel_(new QLabel)
    , statusSource_(new QLabel(QStringLiteral("no data")))
    , statusFrames_(new QLabel)
    , statusRun_(new QLabel)
    , recentMenu_(nullptr)
    , livePanel_(new LiveSourcePanel)
    , liveWindow_(new QDoubleSpinBox) {
    setWindowTitle(QStringLiteral("vgyro - virtual gyroscope"));
    bodePlot_->setTitle(QStringLiteral("Frequency response: common rate to fused rate"));
    bodePlot_->setEmptyText(QStringLiteral("no filter yet"));
    tabs_->addTab(timeView_, QStringLiteral("Time"));
    tabs_->addTab(bodePlot_, QStringLiteral("Bode"));
    tabs_->addTab(allanView_, QStringLiteral("Allan"));

    statisticsView_->setModel(statisticsModel_);
    statisticsView_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    statisticsView_->verticalHeader()->hide();
    statisticsView_->setAlternatingRowColors(true);
    auto* statistics = new QWidget;
    auto* statisticsLayout = new QVBoxLayout(statistics);
    statisticsLayout->setContentsMargins(0, 0, 0, 0);
    statisticsLayout->addWidget(statisticsSpanLabel_);
    statisticsLayout->addWidget(statisticsView_);
    auto* central = new QSplitter(Qt::Vertical);
    central->addWidget(tabs_);
    central->addWidget(statistics);
    central->setStretchFactor(0, 3);
    central->setStretchFactor(1, 1);
    central->setSizes({700, 260});
    statisticsView_->setMinimumHeight(120);
    setCentralWidget(central);

    liveWindow_->setRange(LiveFusion::kMinWindowS, LiveFusion::kMaxWindowS);
    liveWindow_->setValue(LiveFusion::kDefaultWindowS);
    liveWindow_->setSuffix(QStringLiteral(" s"));
    liveWindow_->setToolTip(QStringLiteral("the time span the live plots show"));
    liveWindow_->setObjectName(QStringLiteral("liveWindow"));
    auto* live = new QWidget;
    auto* liveLayout = new QFormLayout(live);
    liveLayout->setContentsMargins(0, 0, 0, 0);
    liveLayout->addRow(livePanel_);
    liveLayout->addRow(QStringLiteral("plot window"), liveWindow_);
    sourcePanel_->addSection(QStringLiteral("Live (serial port or replay)"), live);
    connect(liveWindow_, &QDoubleSpinBox::valueChanged, this, [this](double windowS) {
        if (live_) {
            live_->setWindowS(windowS);
        }
    });
    connect(livePanel_, &LiveSourcePanel::sourceConnected, this, &MainWindow::startLive);
    connect(livePanel_, &LiveSourcePanel::sourceDisconnected, this, &MainWindow::stopLive);

    createDocks();
    createMenus();
    createStatusBar();

    QSettings settings;
    restoreGeometry(settings.value(kGeometryKey).toByteArray());
    if (restoreState(settings.value(kStateKey).toByteArray())) {
        defaultDockSizes_ = nullptr; // the user's own layout
    }
    filterPanel_->setQOmega(settings.value(kQOmegaKey, 1e4).toDouble());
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
        arrayPanel_->setFilterOptions(options);
    } catch (const std::invalid_argument&) {
        // A settings file edited by hand: keep the defaults.
    }

    connect(fusion_, &FusionController::resultReady, this, &MainWindow::showResult);
    connect(fusion_, &FusionController::runFailed, this, [this](const QString& message) {
        statusRun_->setText(QStringLiteral("filter failed: %1").arg(message));
        arrayPanel_->showProblem(message);
    });
    connect(sourcePanel_, &SourcePanel::openFileRequested, this, &MainWindow::chooseFile);
    connect(sourcePanel_, &SourcePanel::columnMappingRequested, this,
            &MainWindow::editColumnMapping);
    connect(sourcePanel_, &SourcePanel::simulateRequested, this, &MainWindow::simulate);
    connect(filterPanel_, &FilterPanel::qOmegaChanged, this, &MainWindow::requestFusion);
    connect(arrayPanel_, &ArrayModelPanel::changed, this, &MainWindow::onDataParametersChanged);
    connect(referencePanel_, &ReferencePanel::changed, this, &MainWindow::requestFusion);
    connect(timeView_, &TimeSeriesView::timeRangeChanged, this, &MainWindow::onTimeRangeChanged);
    connect(allanView_, &AllanView::applyRequested, this, &MainWindow::applyNoise);
    // The Allan curves cost a second on long records: computed when the tab is looked at.
    connect(tabs_, &QTabWidget::currentChanged, this, [this] {
        if (tabs_->currentWidget() == allanView_) {
            computeAllan();
        }
    });
}

bool MainWindow::showTab(const QString& name) {
    const std::pair<QString, QWidget*> tabs[] = {{QStringLiteral("time"), timeView_},
                                                 {QStringLiteral("bode"), bodePlot_},
                                                 {QStringLiteral("allan"), allanView_}};
    for (const auto& [tabName, widget] : tabs) {
        if (tabName == name) {
            tabs_->setCurrentWidget(widget);
            return true;
        }
    }
    return false;
}

void MainWindow::computeAllan() {
    if (!lastResult_) {
        return;
    }
    const std::pair key{lastResult_->request.dataRevision, lastResult_->request.qOmega};
    if (allanShows_ != key) {
        allanShows_ = key;
        allanView_->compute(lastResult_->request);
    }
}

void MainWindow::applyNoise(const std::vector<double>& arwDegPerSqrtHour,
                            const std::vector<std::optional<double>>& rrwDegPerHourPerSqrtHour,
                            const std::optional<Eigen::MatrixXd>& correlation) {
    ArrayParameters current = arrayPanel_->parameters();
    for (std::size_t i = 0;
         i < rrwDegPerHourPerSqrtHour.size() && i < current.rrwDegPerHourPerSqrtHour.size(); ++i) {
        if (rrwDegPerHourPerSqrtHour[i]) {
            current.rrwDegPerHourPerSqrtHour[i] = *rrwDegPerHourPerSqrtHour[i];
        }
    }
    try {
        arrayPanel_->setNoise(arwDegPerSqrtHour, current.rrwDegPerHourPerSqrtHour,
                              correlation ? correlation : current.correlationMatrix);
    } catch (const std::invalid_argument& error) {
        showError(QStringLiteral("Cannot apply the fit"), QString::fromUtf8(error.what()));
    }
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
    // One column on the left, so the plots and the table get the window's width: the
    // filter and the reference always in view, source and array model as tabs below.
    QDockWidget* filter = dock(*this, QStringLiteral("Filter"), QStringLiteral("filterDock"),
                               filterPanel_, Qt::LeftDockWidgetArea);
    QDockWidget* reference =
        dock(*this, QStringLiteral("Reference"), QStringLiteral("referenceDock"), referencePanel_,
             Qt::LeftDockWidgetArea);
    QDockWidget* source = dock(*this, QStringLiteral("Source"), QStringLiteral("sourceDock"),
                               sourcePanel_, Qt::LeftDockWidgetArea);
    QDockWidget* array = dock(*this, QStringLiteral("Array model"), QStringLiteral("arrayDock"),
                              arrayPanel_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(source, array);
    source->raise();
    defaultDockSizes_ = [this, filter, reference, source] {
        // The column as wide as its panels need (at most a third of the window), the filter
        // and the reference as tall as theirs, the tabs get the rest.
        const int width =
            std::min(std::max({filterPanel_->sizeHint().width(), arrayPanel_->sizeHint().width(),
                               sourcePanel_->sizeHint().width()}),
                     this->width() / 3);
        resizeDocks({filter}, {width}, Qt::Horizontal);
        const int column = filter->height() + reference->height() + source->height();
        const int filterHeight = fullHeight(*filter);
        const int referenceHeight = fullHeight(*reference);
        resizeDocks({filter, reference, source},
                    {filterHeight, referenceHeight, column - filterHeight - referenceHeight},
                    Qt::Vertical);
    };
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
    file->addAction(QStringLiteral("&Open recording..."), QKeySequence::Open, this,
                    &MainWindow::chooseFile);
    file->addAction(QStringLiteral("Column &mapping..."), QKeySequence(QStringLiteral("Ctrl+M")),
                    this, &MainWindow::editColumnMapping);
    recentMenu_ = file->addMenu(QStringLiteral("Open &recent"));
    QMenu* simulateMenu = file->addMenu(QStringLiteral("&Simulate preset"));
    for (const std::string& name : scenarioNames()) {
        const QString preset = QString::fromStdString(name);
        simulateMenu->addAction(preset, this,
                                [this, preset] { simulate(preset, sourcePanel_->seed()); });
    }
    file->addSeparator();
    file->addAction(QStringLiteral("Open s&ession..."),
                    QKeySequence(QStringLiteral("Ctrl+Shift+O")), this,
                    &MainWindow::chooseSessionToOpen);
    file->addAction(QStringLiteral("Sa&ve session..."), QKeySequence::Save, this,
                    &MainWindow::chooseSessionToSave);
    file->addSeparator();
    QMenu* exportMenu = file->addMenu(QStringLiteral("&Export"));
    exportMenu->addAction(QStringLiteral("Current &plot (PNG, SVG, PDF)..."),
                          QKeySequence(QStringLiteral("Ctrl+E")), this,
                          &MainWindow::exportCurrentPlot);
    exportMenu->addAction(QStringLiteral("&All plots to a folder..."), this,
                          &MainWindow::exportAllPlots);
    exportMenu->addAction(QStringLiteral("&Statistics table (CSV, Markdown)..."), this,
                          &MainWindow::exportStatistics);
    exportMenu->addAction(QStringLiteral("&Fused time series (CSV)..."), this,
                          &MainWindow::exportFusedSeries);
    file->addAction(QStringLiteral("Write &report..."), QKeySequence(QStringLiteral("Ctrl+R")),
                    this, &MainWindow::chooseReportFolder);
    file->addSeparator();
    file->addAction(QStringLiteral("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
    view->addAction(QStringLiteral("&Reset zoom (whole recording)"),
                    QKeySequence(QStringLiteral("Ctrl+0")), this, [this] {
                        timeView_->resetZoom();
                        bodePlot_->resetZoom();
                    });
    view->addAction(QStringLiteral("&Time plots"), QKeySequence(QStringLiteral("Ctrl+1")), this,
                    [this] { tabs_->setCurrentWidget(timeView_); });
    view->addAction(QStringLiteral("&Bode plot"), QKeySequence(QStringLiteral("Ctrl+2")), this,
                    [this] { tabs_->setCurrentWidget(bodePlot_); });
    view->addAction(QStringLiteral("&Allan deviation"), QKeySequence(QStringLiteral("Ctrl+3")),
                    this, [this] { tabs_->setCurrentWidget(allanView_); });
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        view->addAction(d->toggleViewAction());
    }

    QMenu* analysis = menuBar()->addMenu(QStringLiteral("&Analysis"));
    // Tuning at the turntable without reaching for the mouse: a decade or a tenth of one.
    for (const auto& [text, keys, decades] :
         {std::tuple{"q_omega up a &decade", "Ctrl+Up", 1.0},
          std::tuple{"q_omega down a d&ecade", "Ctrl+Down", -1.0},
          std::tuple{"q_omega up a tenth of a decade", "Ctrl+Shift+Up", 0.1},
          std::tuple{"q_omega down a tenth of a decade", "Ctrl+Shift+Down", -0.1}}) {
        analysis->addAction(QString::fromUtf8(text), QKeySequence(QString::fromUtf8(keys)), this,
                            [this, step = decades] { filterPanel_->stepDecades(step); });
    }
    analysis->addSeparator();
    analysis->addAction(QStringLiteral("q_omega &sweep..."), QKeySequence(QStringLiteral("Ctrl+W")),
                        this, &MainWindow::showSweepDialog);
    analysis->addAction(QStringLiteral("Re-filter the live &history with this q_omega"),
                        QKeySequence(QStringLiteral("Ctrl+Shift+R")), this, [this] {
                            if (live_) {
                                live_->refilterHistory();
                            }
                        });

    QMenu* help = menuBar()->addMenu(QStringLiteral("&Help"));
    help->addAction(QStringLiteral("&About vgyro"), this, [this] {
        QMessageBox::about(this, QStringLiteral("About vgyro"),
                           QStringLiteral("<b>vgyro</b>: the virtual gyroscope.<br>Fuses a MEMS "
                                          "gyro array with the direct and the differencing "
                                          "Kalman models.<br>Command-line twin: vgyro-cli."));
    });
    updateRecentMenu();
}

void MainWindow::createStatusBar() {
    statusBar()->addWidget(statusSource_, 1);
    statusBar()->addPermanentWidget(statusFrames_);
    statusBar()->addPermanentWidget(statusRun_);
}

// ------------------------------------------------------------------------------ sources

void MainWindow::openFile(const QString& path) {
    loadFile(path, MappingMemory::recallFor(path));
}

void MainWindow::loadFile(const QString& path, const std::optional<ColumnMapping>& mapping) {
    mappingFile_ = path;
    startLoad([path, mapping](
                  LoadProgress* progress) { return loadRecordingFile(path, progress, mapping); },
              path);
}

void MainWindow::openFileAskingMapping(const QString& path) {
    if (MappingMemory::recallFor(path)) {
        openFile(path);
    } else {
        askColumnMapping(path);
    }
}

void MainWindow::editColumnMapping() {
    if (mappingFile_.isEmpty()) {
        showError(QStringLiteral("No file"), QStringLiteral("Open a recording first."));
        return;
    }
    askColumnMapping(mappingFile_);
}

void MainWindow::askColumnMapping(const QString& path) {
    try {
        // The mapping the file is shown with, else the remembered one, else detection's.
        std::optional<ColumnMapping> initial;
        if (source_ && source_->origin.filePath == path) {
            initial = source_->origin.mapping;
        }
        if (!initial) {
            initial = MappingMemory::recallFor(path);
        }
        auto* dialog =
            new ColumnMappingDialog(path, initial ? *initial : detectedMapping(path), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &QDialog::accepted, this, [this, dialog, path] {
            const ColumnMapping mapping = dialog->mapping();
            try {
                MappingMemory::remember(fileLayoutKey(path), mapping);
            } catch (const std::exception& error) {
                statusBar()->showMessage(QString::fromUtf8(error.what()), 5000);
            }
            loadFile(path, mapping);
        });
        dialog->open();
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot read the file"), QString::fromUtf8(error.what()));
        emit loadFailed(QString::fromUtf8(error.what()));
    }
}

void MainWindow::simulate(const QString& scenarioName, std::uint64_t seed) {
    startLoad([scenarioName, seed](LoadProgress*) { return simulateScenario(scenarioName, seed); },
              scenarioName);
}

void MainWindow::startLoad(const std::function<LoadOutcome(LoadProgress*)>& load,
                           const QString& what) {
    if (loadProgress_) {
        loadProgress_->cancel = true; // the newer load wins
    }
    auto progress = std::make_shared<LoadProgress>();
    loadProgress_ = progress;
    statusSource_->setText(QStringLiteral("loading %1 ...").arg(what));
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    auto* ticker = new QTimer(watcher);
    connect(ticker, &QTimer::timeout, this, [this, progress, what] {
        statusSource_->setText(QStringLiteral("loading %1 ... %2 %")
                                   .arg(what)
                                   .arg(static_cast<int>(100.0 * progress->fraction.load())));
    });
    ticker->start(200);
    connect(watcher, &QFutureWatcher<LoadOutcome>::finished, this, [this, watcher, progress] {
        LoadOutcome outcome = watcher->result();
        watcher->deleteLater();
        if (loadProgress_ != progress) {
            return; // superseded by a newer load
        }
        loadProgress_.reset();
        if (!outcome.source) {
            statusSource_->setText(source_ ? describeSource(*source_) : QStringLiteral("no data"));
            showError(QStringLiteral("Cannot load the data"), outcome.error);
            emit loadFailed(outcome.error);
            return;
        }
        applySource(std::move(*outcome.source), nullptr);
    });
    watcher->setFuture(QtConcurrent::run([load, progress] { return load(progress.get()); }));
}

void MainWindow::applySource(LoadedSource source, const Session* session) {
    source_ = std::move(source);
    const Recording& recording = *source_->recording;
    if (source_->origin.kind == SourceOrigin::Kind::File) {
        addRecentFile(source_->origin.filePath);
    }
    statusSource_->setText(describeSource(*source_));
    statusFrames_->setText(source_->warnings.join(QStringLiteral("; ")));
    sourcePanel_->showSource(describeSource(*source_));
    setWindowTitle(QStringLiteral("vgyro - %1").arg(source_->title));

    arrayPanel_->setArrayShape(recording.gyroCount(), recording.fsHz);
    referencePanel_->setSource(recording.referenceDps.has_value(), recording.fsHz);
    {
        // One filter run for the whole change, not one per field.
        const QSignalBlocker blockArray(arrayPanel_);
        const QSignalBlocker blockReference(referencePanel_);
        const QSignalBlocker blockFilter(filterPanel_);
        try {
            if (session) {
                arrayPanel_->setParameters(session->array);
                filterPanel_->setQOmega(session->qOmega);
                referencePanel_->setValues(session->referenceValues);
                referencePanel_->setMode(session->referenceMode);
            } else if (source_->noise) {
                arrayPanel_->setNoise(source_->noise->arwDegPerSqrtHour,
                                      source_->noise->rrwDegPerHourPerSqrtHour,
                                      source_->noise->arwCorrelation);
            }
        } catch (const std::invalid_argument& error) {
            showError(QStringLiteral("Parameters do not fit the data"),
                      QString::fromStdString(error.what()));
        }
    }
    timeView_->showRecording(source_->recording, source_->channelSummaries);
    if (session) {
        timeView_->setComparedGyro(session->comparedGyro);
        pendingView_ = session->view;
    }
    statisticsSpan_.reset();
    statisticsSpanLabel_->setText(QStringLiteral("statistics over the whole recording"));
    lastResult_.reset();
    emit sourceLoaded();
    onDataParametersChanged();
}

// ------------------------------------------------------------------------------ fusion

void MainWindow::onDataParametersChanged() {
    ++dataRevision_;
    if (live_) {
        configureLive();
        return;
    }
    requestFusion();
}

void MainWindow::requestFusion() {
    if (live_) {
        live_->setQOmega(filterPanel_->qOmega()); // from the next block
        live_->setReference(referencePanel_->choice());
        return;
    }
    if (!source_) {
        return;
    }
    FusionRequest request;
    request.recording = source_->recording;
    try {
        request.array = std::make_shared<const GyroArrayModel>(arrayPanel_->arrayModel());
        arrayPanel_->showProblem({});
    } catch (const std::invalid_argument& error) {
        arrayPanel_->showProblem(QString::fromStdString(error.what()));
        return;
    }
    request.options = arrayPanel_->filterOptions();
    request.reference = referencePanel_->choice();
    request.qOmega = filterPanel_->qOmega();
    request.statisticsSpan = statisticsSpan_;
    request.dataRevision = dataRevision_;
    statusRun_->setText(QStringLiteral("filtering ..."));
    fusion_->submit(std::move(request));
}

void MainWindow::onTimeRangeChanged(double t0S, double t1S) {
    if (!source_ || live_) {
        return; // live statistics cover the window, whatever the plots show
    }
    const Recording& recording = *source_->recording;
    const double first = recording.timeS(0);
    const double last = recording.timeS(recording.sampleCount() - 1);
    std::optional<SampleSpan> span;
    if (t0S > first || t1S < last) {
        try {
            span = sampleSpanForTime(recording.timeS, std::max(t0S, first), std::min(t1S, last));
            if (span->count < 2) {
                span.reset();
            }
        } catch (const std::invalid_argument&) {
            span.reset(); // the view shows no sample: keep the whole-recording figures
        }
    }
    if (span.has_value() == statisticsSpan_.has_value() &&
        (!span ||
         (span->first == statisticsSpan_->first && span->count == statisticsSpan_->count))) {
        return;
    }
    statisticsSpan_ = span;
    statisticsSpanLabel_->setText(
        span ? QStringLiteral("statistics over the zoomed span t = %1 .. %2 s (%3 samples)")
                   .arg(recording.timeS(span->first), 0, 'f', 3)
                   .arg(recording.timeS(span->first + span->count - 1), 0, 'f', 3)
                   .arg(span->count)
             : QStringLiteral("statistics over the whole recording"));
    requestFusion();
}

void MainWindow::showResult(const FusionResultPtr& result) {
    if (!source_ || result->request.recording != source_->recording) {
        return;
    }
    lastResult_ = result;
    timeView_->showResult(result);
    referencePanel_->showResolved(result->resolvedReference);
    filterPanel_->showResponse(result->bandwidth.hz, result->bandwidth.converged, result->dcGain,
                               source_->recording->fsHz);

    std::vector<BodeCurveSpec> curves;
    std::vector<BandwidthMarker> markers;
    for (const BodeSeries& series : result->bode) {
        curves.push_back({series.label, series.curve.frequencyHz, series.curve.magnitudeDb,
                          series.curve.phaseDeg, bodeColor(series),
                          series.current || !series.qOmega});
        if (series.current && series.bandwidthHz) {
            markers.push_back({QStringLiteral("-3 dB: %1 Hz").arg(*series.bandwidthHz, 0, 'g', 4),
                               *series.bandwidthHz, bodeColor(series)});
        }
    }
    bodePlot_->setResponses(std::move(curves));
    bodePlot_->setBandwidthMarkers(markers);
    statisticsModel_->setTable(statisticsTable(*result, source_->title.toStdString()));
    statusRun_->setText(QStringLiteral("filters: %1 ms").arg(result->elapsedMs, 0, 'f', 1));
    if (tabs_->currentWidget() == allanView_) {
        computeAllan();
    }
    if (pendingView_) {
        timeView_->axisGroup()->setRange(pendingView_->t0S, pendingView_->t1S);
        pendingView_.reset();
    }
    emit resultShown();
}

bool MainWindow::isBusy() const {
    return loadProgress_ != nullptr || fusion_->isBusy();
}

// ---------------------------------------------------------------------------------- live

void MainWindow::startLive(std::shared_ptr<LiveSource> source) {
    stopLive();
    live_ = std::make_unique<LiveFusion>(std::move(source));
    connect(live_.get(), &LiveFusion::shapeKnown, this, &MainWindow::onLiveShape);
    connect(live_.get(), &LiveFusion::failed, this, [this](const QString& message) {
        statusRun_->setText(QStringLiteral("live filter: %1").arg(message));
    });
    // Both made in the live filters' thread, at most 30 frames/s and once a second.
    connect(live_.get(), &LiveFusion::frameReady, this, &MainWindow::showLiveFrame);
    connect(live_.get(), &LiveFusion::statisticsReady, this, &MainWindow::showLiveStatistics);
    live_->setWindowS(liveWindow_->value());
    live_->setReference(referencePanel_->choice());
    statusSource_->setText(
        QStringLiteral("live: %1 (waiting for samples)").arg(live_->source()->description()));
}

void MainWindow::stopLive() {
    if (live_) {
        showLiveFrame(); // the last picture stays
        live_.reset();
    }
}

void MainWindow::onLiveShape(const LiveShape& shape) {
    arrayPanel_->setArrayShape(shape.gyroCount, shape.fsHz);
    // No reference column in a stream unless its frames carry one; the panel decides.
    configureLive();
}

void MainWindow::configureLive() {
    if (!live_ || !live_->shape()) {
        return;
    }
    try {
        live_->configure(arrayPanel_->arrayModel(), arrayPanel_->filterOptions(),
                         filterPanel_->qOmega());
        arrayPanel_->showProblem({});
    } catch (const std::invalid_argument& error) {
        arrayPanel_->showProblem(QString::fromUtf8(error.what()));
    }
}

void MainWindow::showLiveFrame() {
    if (!live_) {
        return;
    }
    const LiveFrame frame = live_->latestFrame();
    if (!frame.samples || frame.samples == lastResult_) {
        return; // shown already (frames queued while the GUI was busy)
    }
    lastResult_ = frame.samples;
    // Two points per pixel column of the whole window, every sample once the user zoomed in.
    const QWidget* canvas = timeView_->rawPlot()->canvas();
    live_->setPlotColumns(static_cast<int>(canvas->width() * canvas->devicePixelRatioF()));
    timeView_->showLive(timeView_->rawPlot()->isZoomed() ? frame.samples : frame.display);
}

void MainWindow::showLiveStatistics(const FusionResultPtr& result) {
    if (!live_) {
        return;
    }
    // Made in the live filters' thread: here only the table is filled.
    statisticsModel_->setTable(
        statisticsTable(*result, live_->source()->description().toStdString()));
    statisticsSpanLabel_->setText(
        QStringLiteral("statistics over the last %1 s of the live stream (%2 samples)")
            .arg(liveWindow_->value())
            .arg(result->request.recording->sampleCount()));
    filterPanel_->showResponse(result->bandwidth.hz, result->bandwidth.converged, result->dcGain,
                               result->request.recording->fsHz);
    // The status line with the statistics: a once-a-second figure needs no 30 relayouts/s.
    const LiveCounters counters = live_->source()->counters();
    statusFrames_->setText(QStringLiteral("frames %1, bad %2, checksum %3, dropped %4")
                               .arg(counters.frames)
                               .arg(counters.badFrames)
                               .arg(counters.checksumFailures)
                               .arg(counters.droppedSamples));
    const Recording& recording = *result->request.recording;
    statusSource_->setText(QStringLiteral("live: %1, %2 gyros at %3 Hz, %4 samples")
                               .arg(live_->source()->description())
                               .arg(recording.gyroCount())
                               .arg(recording.fsHz, 0, 'g', 6)
                               .arg(live_->samplesReceived()));
    emit liveStatisticsShown();
}

// ----------------------------------------------------------------------------- sessions

Session MainWindow::session() const {
    Session s;
    if (source_) {
        s.origin = source_->origin;
    }
    s.array = arrayPanel_->parameters();
    s.qOmega = filterPanel_->qOmega();
    s.referenceMode = referencePanel_->mode();
    s.referenceValues = referencePanel_->values();
    if (statisticsSpan_) {
        s.view = timeView_->rawPlot()->visibleTimeRange();
    }
    s.comparedGyro = timeView_->comparedGyro();
    s.live = LiveSession{livePanel_->fields(), liveWindow_->value()};
    return s;
}

void MainWindow::saveSession(const QString& path) const {
    if (!source_) {
        throw SessionError("nothing to save: no data loaded");
    }
    writeSessionFile(path, session());
}

void MainWindow::openSession(const QString& path) {
    Session session;
    try {
        session = readSessionFile(path);
    } catch (const SessionError& error) {
        showError(QStringLiteral("Cannot open the session"), QString::fromUtf8(error.what()));
        emit loadFailed(QString::fromUtf8(error.what()));
        return;
    }
    if (session.live) {
        livePanel_->setFields(session.live->fields);
        liveWindow_->setValue(session.live->windowS);
    }
    auto progress = std::make_shared<LoadProgress>();
    loadProgress_ = progress;
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    connect(watcher, &QFutureWatcher<LoadOutcome>::finished, this,
            [this, watcher, progress, session] {
                LoadOutcome outcome = watcher->result();
                watcher->deleteLater();
                if (loadProgress_ != progress) {
                    return;
                }
                loadProgress_.reset();
                if (!outcome.source) {
                    showError(QStringLiteral("Cannot open the session's data"), outcome.error);
                    emit loadFailed(outcome.error);
                    return;
                }
                applySource(std::move(*outcome.source), &session);
            });
    const SourceOrigin origin = session.origin;
    watcher->setFuture(
        QtConcurrent::run([origin, progress] { return loadOrigin(origin, progress.get()); }));
}

// ------------------------------------------------------------------------------- exports

std::vector<std::pair<QString, QwtPlot*>> MainWindow::namedPlots() const {
    std::vector<std::pair<QString, QwtPlot*>> plots = {
        {QStringLiteral("raw"), timeView_->rawPlot()},
        {QStringLiteral("fused"), timeView_->fusedPlot()},
        {QStringLiteral("errors"), timeView_->errorPlot()},
        {QStringLiteral("bode"), bodePlot_}};
    if (allanView_->plot()->channelCount() > 0) {
        plots.emplace_back(QStringLiteral("allan"), allanView_->plot());
    }
    return plots;
}

void MainWindow::writeReport(const QString& folder) const {
    if (!lastResult_) {
        throw std::runtime_error("nothing to report: no filter result yet");
    }
    QDir dir(folder);
    if (!dir.mkpath(QStringLiteral("."))) {
        throw std::runtime_error(
            QStringLiteral("cannot create the folder %1").arg(folder).toStdString());
    }
    const std::string sourceTitle = source_->title.toStdString();
    const Table table = statisticsTable(*lastResult_, sourceTitle);
    std::ostringstream index;
    index << "# vgyro report: " << sourceTitle << "\n\n";
    for (const std::string& line : resultProvenance(*lastResult_, sourceTitle)) {
        index << "- " << line << "\n";
    }
    index << "\n";
    table.writeMarkdown(index);
    index << "\nFiles: [statistics.csv](statistics.csv), [fused.csv](fused.csv)\n\n";
    for (const auto& [name, plot] : namedPlots()) {
        const PlotExportSettings settings = ExportSettingsDialog::remembered();
        exportPlot(*plot, dir.filePath(name + QStringLiteral(".png")), settings);
        exportPlot(*plot, dir.filePath(name + QStringLiteral(".svg")), settings);
        index << "## " << plot->title().text().toStdString() << "\n\n![" << name.toStdString()
              << "](" << name.toStdString() << ".png)\n\n[SVG](" << name.toStdString()
              << ".svg)\n\n";
    }
    writeTableCsv(dir.filePath(QStringLiteral("statistics.csv")).toStdString(), table);
    writeTableMarkdown(dir.filePath(QStringLiteral("statistics.md")).toStdString(), table);
    writeFusedCsv(dir.filePath(QStringLiteral("fused.csv")).toStdString(), *lastResult_,
                  sourceTitle);
    AtomicFileWriter indexFile(dir.filePath(QStringLiteral("index.md")).toStdString());
    indexFile.stream() << index.str();
    indexFile.commit();
}

// ---------------------------------------------------------------------------- dialogs

void MainWindow::showError(const QString& title, const QString& text) {
    // Not modal to the event loop: the window keeps running and tests can read the box.
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->open();
}

void MainWindow::chooseFile() {
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Open a recording"),
                                                      settings.value(kLastDirectoryKey).toString(),
                                                      QString::fromUtf8(kDataFileFilter));
    if (!path.isEmpty()) {
        settings.setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
        openFileAskingMapping(path);
    }
}

void MainWindow::chooseSessionToOpen() {
    const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Open a session"), {},
                                                      QString::fromUtf8(kSessionFilter));
    if (!path.isEmpty()) {
        openSession(path);
    }
}

void MainWindow::chooseSessionToSave() {
    QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save the session"),
                                                QStringLiteral("session.vgyro.json"),
                                                QString::fromUtf8(kSessionFilter));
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

void MainWindow::exportCurrentPlot() {
    QwtPlot* plot = timeView_->fusedPlot();
    if (tabs_->currentWidget() == bodePlot_) {
        plot = bodePlot_;
    } else if (tabs_->currentWidget() == allanView_) {
        plot = allanView_->plot();
    }
    const QString path =
        QFileDialog::getSaveFileName(this, QStringLiteral("Export the plot"),
                                     QStringLiteral("plot.png"), plotExportFileFilter());
    if (path.isEmpty()) {
        return;
    }
    const auto settings = ExportSettingsDialog::ask(this);
    if (!settings) {
        return;
    }
    try {
        exportPlot(*plot, path, *settings);
        statusBar()->showMessage(QStringLiteral("plot written to %1").arg(path), 5000);
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot export the plot"), QString::fromUtf8(error.what()));
    }
}

void MainWindow::exportAllPlots() {
    const QString folder =
        QFileDialog::getExistingDirectory(this, QStringLiteral("Folder for the plots"));
    if (folder.isEmpty()) {
        return;
    }
    const auto settings = ExportSettingsDialog::ask(this);
    if (!settings) {
        return;
    }
    try {
        for (const auto& [name, plot] : namedPlots()) {
            for (const QString& suffix : plotExportSuffixes()) {
                exportPlot(*plot, QDir(folder).filePath(name + QLatin1Char('.') + suffix),
                           *settings);
            }
        }
        statusBar()->showMessage(QStringLiteral("plots written to %1").arg(folder), 5000);
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot export the plots"), QString::fromUtf8(error.what()));
    }
}

void MainWindow::exportStatistics() {
    if (!lastResult_) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Export the statistics"), QStringLiteral("statistics.csv"),
        QStringLiteral("CSV (*.csv);;Markdown (*.md)"));
    if (path.isEmpty()) {
        return;
    }
    try {
        const Table table = statisticsTable(*lastResult_, source_->title.toStdString());
        if (path.endsWith(QStringLiteral(".md"), Qt::CaseInsensitive)) {
            writeTableMarkdown(path.toStdString(), table);
        } else {
            writeTableCsv(path.toStdString(), table);
        }
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot export the statistics"), QString::fromUtf8(error.what()));
    }
}

void MainWindow::exportFusedSeries() {
    if (!lastResult_) {
        return;
    }
    const QString path =
        QFileDialog::getSaveFileName(this, QStringLiteral("Export the fused rates"),
                                     QStringLiteral("fused.csv"), QStringLiteral("CSV (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    try {
        // The zoomed span when there is one: what the user is looking at.
        writeFusedCsv(path.toStdString(), *lastResult_, source_->title.toStdString(),
                      statisticsSpan_);
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot export the fused rates"), QString::fromUtf8(error.what()));
    }
}

void MainWindow::chooseReportFolder() {
    const QString folder =
        QFileDialog::getExistingDirectory(this, QStringLiteral("Folder for the report"));
    if (folder.isEmpty()) {
        return;
    }
    try {
        writeReport(folder);
        statusBar()->showMessage(QStringLiteral("report written to %1/index.md").arg(folder), 8000);
    } catch (const std::exception& error) {
        showError(QStringLiteral("Cannot write the report"), QString::fromUtf8(error.what()));
    }
}

void MainWindow::showSweepDialog() {
    if (!lastResult_) {
        showError(QStringLiteral("No data"), QStringLiteral("Open or simulate a recording first."));
        return;
    }
    auto* dialog = new SweepDialog(lastResult_->request, source_->title, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

// --------------------------------------------------------------------- recent, closing

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kRecentFilesKey).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles) {
        files.removeLast();
    }
    settings.setValue(kRecentFilesKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value(kRecentFilesKey).toStringList();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        recentMenu_
            ->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()), this,
                        [this, path] { openFile(path); })
            ->setToolTip(path);
    }
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (defaultDockSizes_) {
        // Once the window has its size: before that, the docks would share its growth.
        QTimer::singleShot(0, this, std::exchange(defaultDockSizes_, nullptr));
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState());
    settings.setValue(kQOmegaKey, filterPanel_->qOmega());
    const FilterOptions options = arrayPanel_->filterOptions();
    settings.setValue(kInitialStateKey, options.initialState == InitialStateMode::Zero
                                            ? QStringLiteral("zero")
                                            : QStringLiteral("first"));
    settings.setValue(kP0BiasKey, options.initialBiasVarianceDps2);
    settings.setValue(kP0RateKey, options.initialRateVarianceDps2);
    if (loadProgress_) {
        loadProgress_->cancel = true;
    }
    stopLive();
    event->accept();
}

} // namespace vgyro::ui
