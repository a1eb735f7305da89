#pragma once
// File > Export and File > Write report: the plots as PNG/SVG/PDF, the statistics and the
// fused series of the active flow's last result, and a report folder with all of them. Every
// file goes through a temporary file and a rename; each export says where it went. The
// dialogs start in the folder the last export went to.

#include <QObject>
#include <QString>
#include <functional>
#include <utility>
#include <vector>

class QWidget;
class QwtPlot;

namespace vgyro::ui {

class FusionFlow;
struct PlotExportSettings;

class ExportActions : public QObject {
    Q_OBJECT
public:
    using NamedPlots = std::function<std::vector<std::pair<QString, QwtPlot*>>()>;

    // window: the parent of the dialogs; flow: the active flow; plots: every plot with a
    // file-name stem; currentPlot: the plot "current plot" means.
    ExportActions(QWidget* window, std::function<const FusionFlow&()> flow, NamedPlots plots,
                  std::function<QwtPlot*()> currentPlot);

    void exportCurrentPlot();
    // What exportCurrentPlot does once the path and the settings are chosen.
    void writeCurrentPlot(const QString& path, const PlotExportSettings& settings);
    void exportAllPlots();
    void exportStatistics();
    void exportFusedSeries();
    void chooseReportFolder();
    // Every plot (PNG and SVG), the statistics (CSV and Markdown), the fused series (CSV)
    // and an index.md that shows them into `folder`. Throws std::runtime_error.
    void writeReport(const QString& folder) const;

signals:
    // Where an export went ("plot written to /a/b.png") and its folder, for the status bar.
    void written(const QString& message, const QString& folder);
    void failed(const QString& title, const QString& text);

private:
    // Runs write(), reporting success as `done` or the error under `title`.
    void attempt(const QString& title, const QString& done, const QString& folder,
                 const std::function<void()>& write);

    QWidget* window_;
    std::function<const FusionFlow&()> flow_;
    NamedPlots plots_;
    std::function<QwtPlot*()> currentPlot_;
};

} // namespace vgyro::ui
