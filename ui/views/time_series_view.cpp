#include "ui/views/time_series_view.hpp"

#include "ui/plots/canvas_aligner.hpp"
#include "ui/plots/last_clicked_plot.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/plots/time_plot.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>
#include <qwt_text_label.h>

namespace vgyro::ui {

namespace {

// A whole series over the recording's time stamps, kept alive by `owner`.
SeriesView over(const Recording& recording, const std::shared_ptr<const void>& owner,
                const double* values, qsizetype stride = 1) {
    return {owner, recording.timeS.ref(), values, recording.sampleCount(), stride};
}

SeriesView vectorOver(const Recording& recording, const std::shared_ptr<const Eigen::VectorXd>& v) {
    return over(recording, v, v->data());
}

// Decades as "1e+04", not the locale's "10,000": narrow labels keep the axes aligned.
class DecadeScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double value) const override { return QString::number(value, 'g', 3); }
};

QString channelTitle(const Recording& recording, int gyro) {
    const auto index = static_cast<std::size_t>(gyro);
    return index < recording.channelNames.size()
               ? QString::fromStdString(recording.channelNames[index])
               : QStringLiteral("gyro%1").arg(gyro + 1);
}

} // namespace

TimeSeriesView::TimeSeriesView(QWidget* parent)
    : QWidget(parent)
    , raw_(new TimePlot(QStringLiteral("rate"), QStringLiteral("deg/s")))
    , fused_(new TimePlot(QStringLiteral("rate"), QStringLiteral("deg/s")))
    , errors_(new TimePlot(QStringLiteral("error"), QStringLiteral("deg/s")))
    , qOmega_(new TimePlot(QStringLiteral("q_omega"), QStringLiteral("deg/h")))
    , axes_(new TimeAxisGroup(this))
    , aligner_(new CanvasAligner(this))
    , comparedGyro_(new QComboBox) {
    // The unit in every title too: a y axis a few lines long has no room for its own.
    raw_->setTitle(QStringLiteral("Raw gyro channels [deg/s]"));
    fused_->setTitle(QStringLiteral("Fused rates [deg/s]"));
    errors_->setTitle(QStringLiteral("Errors against the reference [deg/s]"));
    raw_->setEmptyText(QStringLiteral("no data: open a file or simulate an array"));
    fused_->setEmptyText(QStringLiteral("filtering..."));
    errors_->setEmptyText(QStringLiteral("no reference: errors need a reference"));
    qOmega_->setTitle(QStringLiteral("Adaptive q_omega [deg/h]"));
    qOmega_->setEmptyText(QStringLiteral("adaptive model off (filter panel)"));
    // The bank is log-spaced over decades: a linear axis would show only its top decade.
    qOmega_->setAxisScaleEngine(QwtAxis::YLeft, new QwtLogScaleEngine());
    qOmega_->setAxisScaleDraw(QwtAxis::YLeft, new DecadeScaleDraw());
    for (TimePlot* plot : plots()) {
        axes_->addPlot(plot);
        aligner_->addPlot(plot);
        // Four plots share the tab's height: titles in the text size leave their canvases
        // room on a 720 px screen (Qwt's default title is much larger).
        QFont title = font();
        title.setBold(true);
        plot->titleLabel()->setFont(title);
        for (const QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft}) {
            QwtText axisTitle = plot->axisTitle(axis);
            axisTitle.setFont(font());
            plot->setAxisTitle(axis, axisTitle);
        }
    }
    // The plots share their time axis: its title once, under the lowest.
    for (TimePlot* plot : {raw_, fused_, errors_}) {
        plot->setTimeAxisTitleShown(false);
    }
    clicked_ = new LastClickedPlot({raw_, fused_, errors_, qOmega_}, fused_, this);
    comparedGyro_->setToolTip(QStringLiteral("the raw gyro drawn beside the fused rates"));

    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(raw_);
    splitter->addWidget(fused_);
    splitter->addWidget(errors_);
    splitter->addWidget(qOmega_);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(QStringLiteral("compare with")));
    bar->addWidget(comparedGyro_);
    auto* hint = new QLabel(QStringLiteral("drag: zoom - right click: back - Ctrl+right click: all "
                                           "- middle drag: pan - wheel: time zoom"));
    hint->setEnabled(false);
    hint->setWordWrap(true); // on two lines in a narrow window
    hint->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    bar->addWidget(hint, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(splitter, 1);

    connect(axes_, &TimeAxisGroup::rangeChanged, this, &TimeSeriesView::timeRangeChanged);
    connect(comparedGyro_, &QComboBox::currentIndexChanged, this, &TimeSeriesView::showFused);
}

void TimeSeriesView::setRecording(std::shared_ptr<const Recording> recording,
                                  std::vector<SeriesSummaryPtr> channelSummaries) {
    recording_ = std::move(recording);
    channelSummaries_ = std::move(channelSummaries);
    if (comparedGyro_->count() != recording_->gyroCount()) {
        const QSignalBlocker block(comparedGyro_);
        comparedGyro_->clear();
        for (int i = 0; i < recording_->gyroCount(); ++i) {
            comparedGyro_->addItem(channelTitle(*recording_, i));
        }
    }
    std::vector<TimeCurve> curves;
    for (int i = 0; i < recording_->gyroCount(); ++i) {
        curves.push_back({channelTitle(*recording_, i),
                          over(*recording_, recording_, recording_->ratesDps.data() + i,
                               recording_->gyroCount()),
                          PlotStyle::channelColor(i), 1.0, true, channelSummary(i)});
    }
    raw_->setCurves(std::move(curves));
}

TimePlot* TimeSeriesView::currentPlot() const {
    return static_cast<TimePlot*>(clicked_->current()); // it watches only time plots
}

SeriesSummaryPtr TimeSeriesView::channelSummary(int gyro) const {
    const auto index = static_cast<std::size_t>(gyro);
    return index < channelSummaries_.size() ? channelSummaries_[index] : nullptr;
}

void TimeSeriesView::showRecording(std::shared_ptr<const Recording> recording,
                                   std::vector<SeriesSummaryPtr> channelSummaries) {
    comparedGyro_->clear(); // a new source: its own channel names
    estimateWidthPx_ = kEstimateWidthPx;
    setRecording(std::move(recording), std::move(channelSummaries));
    result_.reset();
    recentErrorViews_.clear();
    fused_->setCanvasNote({});
    fused_->setCurves({});
    errors_->setCurves({});
    qOmega_->setCurves({});
    axes_->resetAll();
}

void TimeSeriesView::showLive(const FusionResultPtr& result) {
    // Hairlines while streaming: a wider pen goes through Qt's stroker, which at 30 frames/s
    // costs the GUI thread a tenth of a core more.
    estimateWidthPx_ = 1.0;
    setRecording(result->request.recording, {});
    showResult(result);
}

void TimeSeriesView::showResult(const FusionResultPtr& result) {
    result_ = result;
    showFused();
}

void TimeSeriesView::showFused() {
    if (!result_ || !recording_ || result_->request.recording != recording_) {
        return;
    }
    const Recording& recording = *recording_;
    const FusionResult& r = *result_;
    const int gyro = std::max(0, comparedGyro_->currentIndex());
    const QString gyroTitle = channelTitle(recording, gyro);
    const QColor gyroColor = PlotStyle::withAlpha(PlotStyle::channelColor(gyro), 160);
    // Titles without q_omega keep their visibility while the slider moves.
    std::vector<TimeCurve> fused;
    fused.push_back(
        {gyroTitle,
         over(recording, recording_, recording.ratesDps.data() + gyro, recording.gyroCount()),
         gyroColor, 1.0, true, channelSummary(gyro)});
    if (r.referenceDps) {
        fused.push_back({QStringLiteral("reference"), vectorOver(recording, r.referenceDps),
                         PlotStyle::roleColor(SeriesRole::Reference), estimateWidthPx_, true,
                         r.summaries.referenceDps});
    }
    fused.push_back({QStringLiteral("differencing"), vectorOver(recording, r.differencingDps),
                     PlotStyle::roleColor(SeriesRole::Differencing), estimateWidthPx_, true,
                     r.summaries.differencingDps});
    fused.push_back({QStringLiteral("direct"), vectorOver(recording, r.directDps),
                     PlotStyle::roleColor(SeriesRole::Direct), estimateWidthPx_, true,
                     r.summaries.directDps});
    if (r.adaptiveDps) {
        fused.push_back({QStringLiteral("adaptive"), vectorOver(recording, r.adaptiveDps),
                         PlotStyle::roleColor(SeriesRole::Adaptive), estimateWidthPx_, true,
                         r.summaries.adaptiveDps});
    }
    // On the canvas, not in the title: a new title would lay the plot out at every step.
    fused_->setCanvasNote(
        QStringLiteral("direct: q_omega = %1 deg/h").arg(r.request.qOmega, 0, 'g', 4));
    fused_->setCurves(std::move(fused));

    std::vector<TimeCurve> errors;
    if (r.referenceDps) {
        const auto gyroIndex = static_cast<std::size_t>(gyro);
        const SeriesSummaryPtr gyroErrorSummary = gyroIndex < r.summaries.gyroErrorsDps.size()
                                                      ? r.summaries.gyroErrorsDps[gyroIndex]
                                                      : nullptr;
        errors.push_back({gyroTitle, recentErrorView(gyroErrorView(result_, gyro)), gyroColor, 1.0,
                          true, gyroErrorSummary});
        errors.push_back({QStringLiteral("differencing"),
                          recentErrorView(estimateErrorView(result_, FusedModel::Differencing)),
                          PlotStyle::roleColor(SeriesRole::Differencing), estimateWidthPx_, true,
                          r.summaries.differencingErrorDps});
        errors.push_back({QStringLiteral("direct"),
                          recentErrorView(estimateErrorView(result_, FusedModel::Direct)),
                          PlotStyle::roleColor(SeriesRole::Direct), estimateWidthPx_, true,
                          r.summaries.directErrorDps});
        if (r.adaptiveDps) {
            errors.push_back({QStringLiteral("adaptive"),
                              recentErrorView(estimateErrorView(result_, FusedModel::Adaptive)),
                              PlotStyle::roleColor(SeriesRole::Adaptive), estimateWidthPx_, true,
                              r.summaries.adaptiveErrorDps});
        }
    }
    errors_->setCurves(std::move(errors));

    std::vector<TimeCurve> qOmega;
    if (r.adaptiveQOmegaDegH) {
        const std::shared_ptr<const Eigen::VectorXf>& q = r.adaptiveQOmegaDegH;
        qOmega.push_back({QStringLiteral("adaptive"),
                          SeriesView::ofFloats(q, recording.timeS.ref(), q->data(), q->size()),
                          PlotStyle::roleColor(SeriesRole::Adaptive), estimateWidthPx_, true,
                          r.summaries.adaptiveQOmegaDegH});
    }
    qOmega_->setCurves(std::move(qOmega));
}

SeriesView TimeSeriesView::recentErrorView(SeriesView view) {
    // A kept view's owner is alive, so its arrays are: equal pointers are the same samples.
    const auto found = std::find_if(
        recentErrorViews_.begin(), recentErrorViews_.end(), [&](const SeriesView& kept) {
            return kept.x == view.x && kept.y == view.y && kept.subtrahend == view.subtrahend &&
                   kept.count == view.count && kept.yStride == view.yStride;
        });
    if (found != recentErrorViews_.end()) {
        recentErrorViews_.splice(recentErrorViews_.begin(), recentErrorViews_, found);
    } else {
        recentErrorViews_.push_front(std::move(view));
        if (recentErrorViews_.size() > kRecentErrorViews) {
            recentErrorViews_.pop_back();
        }
    }
    return recentErrorViews_.front();
}

void TimeSeriesView::resetZoom() {
    axes_->resetAll();
}

int TimeSeriesView::comparedGyro() const {
    return std::max(0, comparedGyro_->currentIndex());
}

void TimeSeriesView::setComparedGyro(int gyro) {
    if (gyro >= 0 && gyro < comparedGyro_->count()) {
        comparedGyro_->setCurrentIndex(gyro);
    }
}

} // namespace vgyro::ui
