#include "ui/window/plot_tabs.hpp"

#include "ui/plots/allan_plot.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/plots/tuning_plot.hpp"
#include "ui/views/allan_view.hpp"
#include "ui/views/table_model.hpp"
#include "ui/views/time_series_view.hpp"
#include "ui/views/tuning_view.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace vgyro::ui {

namespace {
// Three rows of the statistics table; the splitter gives it more when the window has room.
constexpr int kTableMinimumHeightPx = 90;
} // namespace

PlotTabs::PlotTabs(QWidget* parent)
    : QSplitter(Qt::Vertical, parent)
    , tabs_(new QTabWidget)
    , timeView_(new TimeSeriesView)
    , bodePlot_(new BodePlot)
    , allanView_(new AllanView)
    , tuningView_(new TuningView)
    , statisticsModel_(new TableModel(this))
    , statisticsSpan_(new QLabel(QStringLiteral("statistics over the whole recording"))) {
    bodePlot_->setTitle(QStringLiteral("Frequency response: common rate to fused rate"));
    bodePlot_->setEmptyText(QStringLiteral("no filter yet"));
    tabs_->addTab(timeView_, QStringLiteral("Time"));
    tabs_->addTab(bodePlot_, QStringLiteral("Bode"));
    tabs_->addTab(allanView_, QStringLiteral("Allan"));
    tabs_->addTab(tuningView_, QStringLiteral("Tuning"));
    statisticsSpan_->setObjectName(QStringLiteral("statisticsSpan"));
    statisticsSpan_->setWordWrap(true); // a mixed live window says so at length
    auto* table = new QTableView;
    table->setModel(statisticsModel_);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->verticalHeader()->hide();
    table->setAlternatingRowColors(true);
    table->setMinimumHeight(kTableMinimumHeightPx);
    auto* statistics = new QWidget;
    auto* layout = new QVBoxLayout(statistics);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(statisticsSpan_);
    layout->addWidget(table);
    addWidget(tabs_);
    addWidget(statistics);
    setStretchFactor(0, 3);
    setStretchFactor(1, 1);
    setSizes({800, 200});
    connect(tabs_, &QTabWidget::currentChanged, this, [this] {
        if (showsAllan()) {
            emit allanShown();
        }
        if (showsTuning()) {
            emit tuningShown();
        }
    });
}

std::vector<std::pair<QString, QWidget*>> PlotTabs::tabs() const {
    return {{QStringLiteral("&Time plots"), timeView_},
            {QStringLiteral("&Bode plot"), bodePlot_},
            {QStringLiteral("&Allan deviation"), allanView_},
            {QStringLiteral("T&uning (which q_omega?)"), tuningView_}};
}

void PlotTabs::showTab(QWidget* tab) {
    tabs_->setCurrentWidget(tab);
}

bool PlotTabs::showTab(const QString& name) {
    const std::pair<QString, QWidget*> byName[] = {{QStringLiteral("time"), timeView_},
                                                   {QStringLiteral("bode"), bodePlot_},
                                                   {QStringLiteral("allan"), allanView_},
                                                   {QStringLiteral("tuning"), tuningView_}};
    for (const auto& [tabName, widget] : byName) {
        if (tabName == name) {
            tabs_->setCurrentWidget(widget);
            return true;
        }
    }
    return false;
}

bool PlotTabs::showsAllan() const {
    return tabs_->currentWidget() == allanView_;
}

bool PlotTabs::showsTuning() const {
    return tabs_->currentWidget() == tuningView_;
}

QwtPlot* PlotTabs::currentPlot() const {
    if (tabs_->currentWidget() == bodePlot_) {
        return bodePlot_->currentPlot();
    }
    if (tabs_->currentWidget() == allanView_) {
        return allanView_->plot();
    }
    if (tabs_->currentWidget() == tuningView_) {
        return tuningView_->plot();
    }
    return timeView_->currentPlot();
}

std::vector<std::pair<QString, QwtPlot*>> PlotTabs::namedPlots() const {
    std::vector<std::pair<QString, QwtPlot*>> plots = {
        {QStringLiteral("raw"), timeView_->rawPlot()},
        {QStringLiteral("fused"), timeView_->fusedPlot()},
        {QStringLiteral("errors"), timeView_->errorPlot()},
        {QStringLiteral("bode"), bodePlot_->magnitudePlot()},
        {QStringLiteral("bode-phase"), bodePlot_->phasePlot()}};
    if (!timeView_->qOmegaPlot()->curveTitles().isEmpty()) {
        plots.emplace_back(QStringLiteral("adaptive_q_omega"), timeView_->qOmegaPlot());
    }
    if (allanView_->plot()->channelCount() > 0) {
        plots.emplace_back(QStringLiteral("allan"), allanView_->plot());
    }
    if (tuningView_->plot()->hasCurve()) {
        plots.emplace_back(QStringLiteral("tuning"), tuningView_->plot());
    }
    return plots;
}

} // namespace vgyro::ui
