#include "ui/controllers/offline_controller.hpp"

#include "ui/fusion/fusion_worker.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/bode_plot.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/time_axis_group.hpp"
#include "ui/views/time_series_view.hpp"

#include <QLabel>
#include <QTimer>

namespace vgyro::ui {

namespace {

QColor bodeColor(const BodeSeries& series) {
    return PlotStyle::roleColor(series.qOmega ? SeriesRole::Direct : SeriesRole::Differencing);
}

QString wholeRecordingText() {
    return QStringLiteral("statistics over the whole recording");
}

} // namespace

OfflineController::OfflineController(const FlowViews& views, QObject* parent)
    : FusionFlow(views, parent)
    , fusion_(new FusionController(this))
    , loader_(QStringLiteral("loader")) {
    connect(fusion_, &FusionController::resultReady, this, &OfflineController::showResult);
    connect(fusion_, &FusionController::runFailed, this, [this](const QString& message) {
        views_.statusRun->setText(QStringLiteral("filter failed: %1").arg(message));
        views_.array->showProblem(message);
    });
}

OfflineController::~OfflineController() {
    cancelLoad(); // loader_ waits for the load to stop
}

void OfflineController::cancelLoad() {
    if (loadProgress_) {
        loadProgress_->cancel = true;
    }
}

void OfflineController::load(const SourceOrigin& origin, const QString& what,
                             std::optional<Session> session) {
    cancelLoad(); // the newer load wins
    auto progress = std::make_shared<LoadProgress>();
    loadProgress_ = progress;
    views_.statusSource->setText(QStringLiteral("loading %1 ...").arg(what));
    auto* ticker = new QTimer(this);
    connect(ticker, &QTimer::timeout, this, [this, progress, what] {
        views_.statusSource->setText(QStringLiteral("loading %1 ... %2 %")
                                         .arg(what)
                                         .arg(static_cast<int>(100.0 * progress->fraction.load())));
    });
    ticker->start(200);
    loader_.run([origin, progress] { return loadOrigin(origin, progress.get()); },
                [this, ticker, progress, session = std::move(session)](LoadOutcome outcome) {
                    ticker->deleteLater();
                    if (loadProgress_ != progress) {
                        return; // superseded by a newer load
                    }
                    loadProgress_.reset();
                    if (!outcome.source) {
                        views_.statusSource->setText(source_ ? describeSource()
                                                             : QStringLiteral("no data"));
                        emit loadFailed(outcome.error);
                        return;
                    }
                    apply(std::move(*outcome.source), session ? &*session : nullptr);
                });
}

QString OfflineController::describeSource() const {
    const Recording& r = *source_->recording;
    return QStringLiteral("%1: %2 gyros, %3 samples at %4 Hz (%5 s)")
        .arg(source_->title)
        .arg(r.gyroCount())
        .arg(r.sampleCount())
        .arg(r.fsHz, 0, 'g', 6)
        .arg(r.durationS(), 0, 'g', 6);
}

void OfflineController::apply(LoadedSource source, const Session* session) {
    source_ = std::move(source);
    const Recording& recording = *source_->recording;
    views_.statusSource->setText(describeSource());
    views_.statusFrames->setText(source_->warnings.join(QStringLiteral("; ")));
    views_.array->setArrayShape(recording.gyroCount(), recording.fsHz);
    views_.reference->setSource(recording.referenceDps.has_value(), recording.fsHz);
    {
        // One filter run for the whole change, not one per field.
        const QSignalBlocker blockArray(views_.array);
        const QSignalBlocker blockReference(views_.reference);
        const QSignalBlocker blockFilter(views_.filter);
        try {
            if (session) {
                views_.array->setParameters(session->array);
                views_.filter->setQOmega(session->qOmega);
                if (session->adaptive) {
                    views_.filter->adaptiveModel()->setChoice(session->adaptive->enabled,
                                                              session->adaptive->options);
                }
                views_.reference->setValues(session->referenceValues);
                views_.reference->setMode(session->referenceMode);
            } else if (source_->noise) {
                views_.array->setNoise(source_->noise->arwDegPerSqrtHour,
                                       source_->noise->rrwDegPerHourPerSqrtHour,
                                       source_->noise->arwCorrelation);
            }
        } catch (const std::invalid_argument& error) {
            emit problem(QStringLiteral("Parameters do not fit the data"),
                         QString::fromStdString(error.what()));
        }
    }
    views_.time->showRecording(source_->recording, source_->channelSummaries);
    if (session) {
        views_.time->setComparedGyro(session->comparedGyro);
        pendingView_ = session->view;
    }
    statisticsSpan_.reset();
    views_.statisticsSpan->setText(wholeRecordingText());
    lastResult_.reset();
    emit sourceLoaded();
    modelChanged();
}

void OfflineController::modelChanged() {
    ++dataRevision_;
    requestFusion();
}

void OfflineController::tuningChanged() {
    requestFusion();
}

void OfflineController::requestFusion() {
    if (!source_) {
        return;
    }
    const std::optional<GyroArrayModel> array = panelArrayModel();
    if (!array) {
        return;
    }
    FusionRequest request;
    request.recording = source_->recording;
    request.array = std::make_shared<const GyroArrayModel>(*array);
    request.options = views_.array->filterOptions();
    request.reference = views_.reference->choice();
    request.qOmega = views_.filter->qOmega();
    request.adaptive = views_.filter->adaptiveModel()->choice();
    request.statisticsSpan = statisticsSpan_;
    request.dataRevision = dataRevision_;
    views_.statusRun->setText(QStringLiteral("filtering ..."));
    fusion_->submit(std::move(request));
}

void OfflineController::timeRangeChanged(double t0S, double t1S) {
    if (!source_) {
        return;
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
    requestFusion();
}

void OfflineController::showResult(const FusionResultPtr& result) {
    if (!source_ || result->request.recording != source_->recording) {
        return;
    }
    lastResult_ = result;
    views_.time->showResult(result);
    views_.reference->showResolved(result->resolvedReference);

    std::vector<BodeCurveSpec> curves;
    std::vector<BandwidthMarker> markers;
    for (const BodeSeries& series : result->bode) {
        curves.push_back({QString::fromStdString(series.label), series.curve.frequencyHz,
                          series.curve.magnitudeDb, series.curve.phaseDeg, bodeColor(series),
                          series.current || !series.qOmega});
        if (series.current && series.bandwidthHz) {
            markers.push_back({QStringLiteral("-3 dB: %1 Hz").arg(*series.bandwidthHz, 0, 'g', 4),
                               *series.bandwidthHz, bodeColor(series)});
        }
    }
    views_.bode->setResponses(std::move(curves));
    views_.bode->setBandwidthMarkers(std::move(markers));
    const Recording& recording = *source_->recording;
    const std::optional<SampleSpan>& span = result->request.statisticsSpan;
    showStatistics(result,
                   span ? QStringLiteral("statistics over the zoomed span t = %1 .. %2 s (%3 "
                                         "samples)")
                              .arg(recording.timeS(span->first), 0, 'f', 3)
                              .arg(recording.timeS(span->first + span->count - 1), 0, 'f', 3)
                              .arg(span->count)
                        : wholeRecordingText());
    views_.statusRun->setText(
        result->fromCache ? QStringLiteral("filters: recent result (computed in %1 ms)")
                                .arg(result->elapsedMs, 0, 'f', 1)
                          : QStringLiteral("filters: %1 ms").arg(result->elapsedMs, 0, 'f', 1));
    if (pendingView_) {
        views_.time->axisGroup()->setRange(pendingView_->t0S, pendingView_->t1S);
        pendingView_.reset();
    }
    emit resultShown();
}

std::uint64_t OfflineController::fusionRunCount() const {
    return fusion_->workerRunCount();
}

bool OfflineController::isBusy() const {
    return loadProgress_ != nullptr || fusion_->isBusy();
}

} // namespace vgyro::ui
