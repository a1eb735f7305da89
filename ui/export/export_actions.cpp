#include "ui/export/export_actions.hpp"

#include "core/io/atomic_file.hpp"
#include "core/pipeline/provenance.hpp"
#include "core/pipeline/result_files.hpp"
#include "ui/controllers/fusion_flow.hpp"
#include "ui/export/export_settings_dialog.hpp"
#include "ui/export/plot_export.hpp"
#include "ui/source/remembered_folder.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <qwt_plot.h>
#include <qwt_text.h>
#include <sstream>
#include <stdexcept>

namespace vgyro::ui {

namespace {

QString folderOf(const QString& path) {
    return QFileInfo(path).absolutePath();
}

} // namespace

ExportActions::ExportActions(QWidget* window, std::function<const FusionFlow&()> flow,
                             NamedPlots plots, std::function<QwtPlot*()> currentPlot)
    : QObject(window)
    , window_(window)
    , flow_(std::move(flow))
    , plots_(std::move(plots))
    , currentPlot_(std::move(currentPlot)) {}

void ExportActions::attempt(const QString& title, const QString& done, const QString& folder,
                            const std::function<void()>& write) {
    try {
        write();
        emit written(done, folder);
    } catch (const std::exception& error) {
        emit failed(title, QString::fromUtf8(error.what()));
    }
}

void ExportActions::exportCurrentPlot() {
    const QString path = QFileDialog::getSaveFileName(
        window_, QStringLiteral("Export the plot"),
        exportFolder().pathFor(QStringLiteral("plot.png")), plotExportFileFilter());
    if (path.isEmpty()) {
        return;
    }
    exportFolder().remember(path);
    const auto settings = ExportSettingsDialog::ask(window_);
    if (!settings) {
        return;
    }
    writeCurrentPlot(path, *settings);
}

void ExportActions::writeCurrentPlot(const QString& path, const PlotExportSettings& settings) {
    attempt(QStringLiteral("Cannot export the plot"),
            QStringLiteral("plot written to %1").arg(path), folderOf(path),
            [&] { exportPlot(*currentPlot_(), path, settings); });
}

void ExportActions::exportAllPlots() {
    const QString folder = QFileDialog::getExistingDirectory(
        window_, QStringLiteral("Folder for the plots"), exportFolder().folder());
    if (folder.isEmpty()) {
        return;
    }
    exportFolder().remember(folder);
    const auto settings = ExportSettingsDialog::ask(window_);
    if (!settings) {
        return;
    }
    attempt(QStringLiteral("Cannot export the plots"),
            QStringLiteral("plots written to %1").arg(folder), folder, [&] {
                for (const auto& [name, plot] : plots_()) {
                    for (const QString& suffix : plotExportSuffixes()) {
                        exportPlot(*plot, QDir(folder).filePath(name + QLatin1Char('.') + suffix),
                                   *settings);
                    }
                }
            });
}

void ExportActions::exportStatistics() {
    const FusionResultPtr result = flow_().lastResult();
    if (!result) {
        return;
    }
    const QString path =
        QFileDialog::getSaveFileName(window_, QStringLiteral("Export the statistics"),
                                     exportFolder().pathFor(QStringLiteral("statistics.csv")),
                                     QStringLiteral("CSV (*.csv);;Markdown (*.md)"));
    if (path.isEmpty()) {
        return;
    }
    exportFolder().remember(path);
    attempt(QStringLiteral("Cannot export the statistics"),
            QStringLiteral("statistics written to %1").arg(path), folderOf(path), [&] {
                const Table table = flow_().statistics(result);
                if (path.endsWith(QStringLiteral(".md"), Qt::CaseInsensitive)) {
                    writeTableMarkdown(path.toStdString(), table);
                } else {
                    writeTableCsv(path.toStdString(), table);
                }
            });
}

void ExportActions::exportFusedSeries() {
    const FusionResultPtr result = flow_().lastResult();
    if (!result) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(
        window_, QStringLiteral("Export the fused rates"),
        exportFolder().pathFor(QStringLiteral("fused.csv")), QStringLiteral("CSV (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    exportFolder().remember(path);
    // The zoomed span when there is one: what the user is looking at.
    attempt(QStringLiteral("Cannot export the fused rates"),
            QStringLiteral("fused rates written to %1").arg(path), folderOf(path), [&] {
                writeFusedCsv(path.toStdString(), {result}, flow_().sourceTitle().toStdString(),
                              flow_().viewedSpan());
            });
}

void ExportActions::chooseReportFolder() {
    const QString folder = QFileDialog::getExistingDirectory(
        window_, QStringLiteral("Folder for the report"), exportFolder().folder());
    if (folder.isEmpty()) {
        return;
    }
    exportFolder().remember(folder);
    attempt(QStringLiteral("Cannot write the report"),
            QStringLiteral("report written to %1/index.md").arg(folder), folder,
            [&] { writeReport(folder); });
}

void ExportActions::writeReport(const QString& folder) const {
    const FusionResultPtr result = flow_().lastResult();
    if (!result) {
        throw std::runtime_error("nothing to report: no filter result yet");
    }
    QDir dir(folder);
    if (!dir.mkpath(QStringLiteral("."))) {
        throw std::runtime_error(
            QStringLiteral("cannot create the folder %1").arg(folder).toStdString());
    }
    const std::string sourceTitle = flow_().sourceTitle().toStdString();
    const Table table = flow_().statistics(result);
    std::ostringstream index;
    index << "# vgyro report: " << sourceTitle << "\n\n";
    for (const std::string& line : resultProvenance({result}, sourceTitle)) {
        index << "- " << line << "\n";
    }
    index << "\n";
    table.writeMarkdown(index);
    index << "\nFiles: [statistics.csv](statistics.csv), [fused.csv](fused.csv)\n\n";
    const PlotExportSettings settings = ExportSettingsDialog::remembered();
    for (const auto& [name, plot] : plots_()) {
        exportPlot(*plot, dir.filePath(name + QStringLiteral(".png")), settings);
        exportPlot(*plot, dir.filePath(name + QStringLiteral(".svg")), settings);
        index << "## " << plot->title().text().toStdString() << "\n\n![" << name.toStdString()
              << "](" << name.toStdString() << ".png)\n\n[SVG](" << name.toStdString()
              << ".svg)\n\n";
    }
    writeTableCsv(dir.filePath(QStringLiteral("statistics.csv")).toStdString(), table);
    writeTableMarkdown(dir.filePath(QStringLiteral("statistics.md")).toStdString(), table);
    writeFusedCsv(dir.filePath(QStringLiteral("fused.csv")).toStdString(), {result}, sourceTitle);
    AtomicFileWriter indexFile(dir.filePath(QStringLiteral("index.md")).toStdString());
    indexFile.stream() << index.str();
    indexFile.commit();
}

} // namespace vgyro::ui
