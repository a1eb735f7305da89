#include "ui/window/main_menus.hpp"

#include "core/sim/scenarios.hpp"
#include "ui/controllers/live_controller.hpp"
#include "ui/export/export_actions.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/source/source_opener.hpp"

#include <QDockWidget>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <tuple>

namespace vgyro::ui {

namespace {

QKeySequence keys(const char* text) {
    return QKeySequence(QString::fromUtf8(text));
}

QMenu* buildFileMenu(QMenuBar& bar, const MenuTargets& t) {
    QMenu* file = bar.addMenu(QStringLiteral("&File"));
    file->addAction(QStringLiteral("&Open recording..."), QKeySequence::Open, t.opener,
                    &SourceOpener::chooseFile);
    file->addAction(QStringLiteral("Column &mapping..."), keys("Ctrl+M"), t.window,
                    t.editColumnMapping);
    QMenu* recent = file->addMenu(QStringLiteral("Open &recent"));
    QMenu* simulateMenu = file->addMenu(QStringLiteral("&Simulate preset"));
    for (const std::string& name : scenarioNames()) {
        const QString preset = QString::fromStdString(name);
        simulateMenu->addAction(preset, t.window, [t, preset] { t.simulate(preset); });
    }
    file->addSeparator();
    file->addAction(QStringLiteral("Open s&ession..."), keys("Ctrl+Shift+O"), t.opener,
                    &SourceOpener::chooseSessionToOpen);
    file->addAction(QStringLiteral("Sa&ve session..."), QKeySequence::Save, t.window,
                    t.saveSession);
    file->addSeparator();
    QMenu* exportMenu = file->addMenu(QStringLiteral("&Export"));
    exportMenu->addAction(QStringLiteral("Current &plot (PNG, SVG, PDF)..."), keys("Ctrl+E"),
                          t.exports, &ExportActions::exportCurrentPlot);
    exportMenu->addAction(QStringLiteral("&All plots to a folder..."), t.exports,
                          &ExportActions::exportAllPlots);
    exportMenu->addAction(QStringLiteral("&Statistics table (CSV, Markdown)..."), t.exports,
                          &ExportActions::exportStatistics);
    exportMenu->addAction(QStringLiteral("&Fused time series (CSV)..."), t.exports,
                          &ExportActions::exportFusedSeries);
    file->addAction(QStringLiteral("Write &report..."), keys("Ctrl+R"), t.exports,
                    &ExportActions::chooseReportFolder);
    file->addSeparator();
    file->addAction(QStringLiteral("&Quit"), QKeySequence::Quit, t.window, &QWidget::close);
    return recent;
}

void buildViewMenu(QMenuBar& bar, const MenuTargets& t) {
    QMenu* view = bar.addMenu(QStringLiteral("&View"));
    view->addAction(QStringLiteral("&Reset zoom (whole recording)"), keys("Ctrl+0"), t.window,
                    t.resetZoom);
    int number = 1;
    for (const auto& [title, tab] : t.tabs) {
        view->addAction(title, QKeySequence(QStringLiteral("Ctrl+%1").arg(number++)), t.window,
                        [t, tab = tab] { t.showTab(tab); });
    }
    view->addSeparator();
    for (QDockWidget* dock : t.docks) {
        view->addAction(dock->toggleViewAction());
    }
}

void buildAnalysisMenu(QMenuBar& bar, const MenuTargets& t) {
    QMenu* analysis = bar.addMenu(QStringLiteral("&Analysis"));
    // Tuning at the turntable without reaching for the mouse: a decade or a tenth of one.
    for (const auto& [text, sequence, decades] :
         {std::tuple{"q_omega up a &decade", "Ctrl+Up", 1.0},
          std::tuple{"q_omega down a d&ecade", "Ctrl+Down", -1.0},
          std::tuple{"q_omega up a tenth of a decade", "Ctrl+Shift+Up", 0.1},
          std::tuple{"q_omega down a tenth of a decade", "Ctrl+Shift+Down", -0.1}}) {
        analysis->addAction(QString::fromUtf8(text), keys(sequence), t.filter,
                            [filter = t.filter, step = decades] { filter->stepDecades(step); });
    }
    analysis->addSeparator();
    analysis->addAction(QStringLiteral("q_omega &sweep..."), keys("Ctrl+W"), t.window, t.showSweep);
    analysis->addAction(QStringLiteral("Re-filter the live &history with this q_omega"),
                        keys("Ctrl+Shift+R"), t.live, &LiveController::refilterHistory);
}

} // namespace

QMenu* buildMainMenus(QMenuBar& bar, const MenuTargets& targets) {
    QMenu* recent = buildFileMenu(bar, targets);
    buildViewMenu(bar, targets);
    buildAnalysisMenu(bar, targets);
    QMenu* help = bar.addMenu(QStringLiteral("&Help"));
    help->addAction(QStringLiteral("&About vgyro"), targets.window, [window = targets.window] {
        QMessageBox::about(window, QStringLiteral("About vgyro"),
                           QStringLiteral("<b>vgyro</b>: the virtual gyroscope.<br>Fuses a MEMS "
                                          "gyro array with the direct and the differencing "
                                          "Kalman models.<br>Command-line twin: vgyro-cli."));
    });
    return recent;
}

} // namespace vgyro::ui
