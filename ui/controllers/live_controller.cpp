#include "ui/controllers/live_controller.hpp"

#include "ui/fusion/live_fusion.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/views/time_series_view.hpp"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>

namespace vgyro::ui {

namespace {

// What the live statistics cover; says so when the window holds estimates of two q_omega.
QString liveSpanText(double windowS, const FusionResult& result,
                     const std::optional<LiveQOmegaChange>& change) {
    QString text = QStringLiteral("statistics over the last %1 s of the live stream (%2 samples)")
                       .arg(windowS)
                       .arg(result.request.recording->sampleCount());
    if (change) {
        // The direct row's q_omega holds for the newest estimates only.
        text += QStringLiteral("; window mixed: direct with q_omega %1 deg/h since %2 s, %3 "
                               "deg/h before (Analysis > Re-filter the live history)")
                    .arg(result.request.qOmega, 0, 'g', 4)
                    .arg(change->sinceS, 0, 'f', 1)
                    .arg(change->previousQOmegaDegH, 0, 'g', 4);
    }
    return text;
}

} // namespace

LiveController::LiveController(const FlowViews& views, QDoubleSpinBox* windowS, QObject* parent)
    : FusionFlow(views, parent)
    , windowS_(windowS) {
    windowS_->setRange(LiveComputation::kMinWindowS, LiveComputation::kMaxWindowS);
    windowS_->setValue(LiveComputation::kDefaultWindowS);
    windowS_->setSuffix(QStringLiteral(" s"));
    windowS_->setToolTip(QStringLiteral("the time span the live plots show"));
    connect(windowS_, &QDoubleSpinBox::valueChanged, this, [this](double seconds) {
        if (live_) {
            live_->setWindowS(seconds);
        }
    });
}

LiveController::~LiveController() = default;

QString LiveController::sourceTitle() const {
    return live_ ? live_->source()->description() : QString();
}

void LiveController::start(std::shared_ptr<LiveSource> source) {
    stop();
    live_ = std::make_unique<LiveFusion>(std::move(source));
    connect(live_.get(), &LiveFusion::shapeKnown, this, [this](const LiveShape& shape) {
        views_.array->setArrayShape(shape.gyroCount, shape.fsHz);
        if (pendingArray_ &&
            pendingArray_->arwDegPerSqrtHour.size() == static_cast<std::size_t>(shape.gyroCount)) {
            try {
                const QSignalBlocker block(views_.array);
                views_.array->setParameters(*pendingArray_);
            } catch (const std::invalid_argument& error) {
                views_.statusRun->setText(QStringLiteral("session's array model: %1")
                                              .arg(QString::fromUtf8(error.what())));
            }
            pendingArray_.reset();
        }
        // No reference column in a stream unless its frames carry one; the panel decides.
        modelChanged();
    });
    connect(live_.get(), &LiveFusion::failed, this, [this](const QString& message) {
        views_.statusRun->setText(QStringLiteral("live filter: %1").arg(message));
    });
    // Both made in the live filters' thread, at most 30 frames/s and once a second.
    connect(live_.get(), &LiveFusion::frameReady, this, &LiveController::showFrame);
    connect(live_.get(), &LiveFusion::statisticsReady, this, &LiveController::showLiveStatistics);
    live_->setWindowS(windowS_->value());
    live_->setReference(views_.reference->choice());
    views_.statusSource->setText(
        QStringLiteral("live: %1 (waiting for samples)").arg(live_->source()->description()));
    emit started();
}

void LiveController::stop() {
    if (live_) {
        showFrame(); // the last picture stays
        live_.reset();
    }
}

void LiveController::refilterHistory() {
    if (live_) {
        live_->refilterHistory();
    }
}

double LiveController::windowS() const {
    return windowS_->value();
}

void LiveController::setWindowS(double seconds) {
    windowS_->setValue(seconds);
}

void LiveController::modelChanged() {
    if (!live_ || !live_->shape()) {
        return;
    }
    if (const std::optional<GyroArrayModel> array = panelArrayModel()) {
        live_->setAdaptive(views_.filter->adaptiveModel()->choice());
        live_->configure(*array, views_.array->filterOptions(), views_.filter->qOmega());
    }
}

void LiveController::tuningChanged() {
    if (live_) {
        live_->setQOmega(views_.filter->qOmega());                    // from the next block
        live_->setAdaptive(views_.filter->adaptiveModel()->choice()); // re-filters on a change
        live_->setReference(views_.reference->choice());
    }
}

void LiveController::showFrame() {
    if (!live_) {
        return;
    }
    const LiveFrame frame = live_->latestFrame();
    if (!frame.samples || frame.samples == lastFrame_) {
        return; // shown already (frames queued while the GUI was busy)
    }
    lastFrame_ = frame.samples;
    // Two points per pixel column of the whole window, every sample once the user zoomed in.
    const QWidget* canvas = views_.time->rawPlot()->canvas();
    live_->setPlotColumns(static_cast<int>(canvas->width() * canvas->devicePixelRatioF()));
    views_.time->showLive(views_.time->rawPlot()->isZoomed() ? frame.samples : frame.display);
}

void LiveController::showLiveStatistics(const FusionResultPtr& result) {
    if (!live_) {
        return;
    }
    // Made in the live filters' thread: here only the table is filled.
    showStatistics(result, liveSpanText(windowS_->value(), *result,
                                        live_->qOmegaChangeWithin(*result->request.recording)));
    // The status line with the statistics: a once-a-second figure needs no 30 relayouts/s.
    const LiveCounters counters = live_->source()->counters();
    views_.statusFrames->setText(QStringLiteral("frames %1, bad %2, checksum %3, dropped %4")
                                     .arg(counters.frames)
                                     .arg(counters.badFrames)
                                     .arg(counters.checksumFailures)
                                     .arg(counters.droppedSamples));
    const Recording& recording = *result->request.recording;
    const QString segment = segmentNote(live_->source()->activity());
    views_.statusSource->setText(
        QStringLiteral("live: %1, %2 gyros at %3 Hz, %4 samples%5")
            .arg(live_->source()->description())
            .arg(recording.gyroCount())
            .arg(recording.fsHz, 0, 'g', 6)
            .arg(live_->samplesReceived())
            .arg(segment.isEmpty() ? QString() : QStringLiteral("; ") + segment));
    emit statisticsShown();
}

} // namespace vgyro::ui
