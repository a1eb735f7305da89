#include "ui/views/tuning_view.hpp"

#include "ui/panels/filter_panel.hpp"
#include "ui/plots/tuning_plot.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

namespace vgyro::ui {

namespace {

// The grid and the refinement as one curve, ascending in q_omega.
TuningCurveSpec curveOf(const QOmegaTuning& tuning) {
    std::vector<TuningPoint> points = tuning.grid;
    points.insert(points.end(), tuning.refinement.begin(), tuning.refinement.end());
    std::sort(points.begin(), points.end(),
              [](const auto& a, const auto& b) { return a.qOmegaDegH < b.qOmegaDegH; });
    TuningCurveSpec spec;
    const bool error = criterionNeedsReference(tuning.criterion);
    spec.valueTitle = error ? QStringLiteral("%1 [deg/s]")
                                  .arg(QString::fromStdString(criterionTitle(tuning.criterion)))
                            : QStringLiteral("log-likelihood [-]");
    spec.logValues = error;
    for (const TuningPoint& point : points) {
        spec.qOmegaDegH.push_back(point.qOmegaDegH);
        spec.values.push_back(point.value);
    }
    spec.flatValue = tuning.differencingValue;
    spec.bestQOmegaDegH = tuning.best.qOmegaDegH;
    spec.bestValue = tuning.best.value;
    return spec;
}

QString meaningOf(TuningCriterion criterion) {
    if (criterion == TuningCriterion::LogLikelihood) {
        return QStringLiteral(
            "No reference: the log-likelihood of the readings under the direct model for each "
            "q_omega. Its maximum estimates the true rate's random-walk strength (how fast the "
            "rate wanders), not the q_omega that follows a manoeuvre best.");
    }
    return QStringLiteral("The direct model's %1 against the reference over the statistics span "
                          "for each q_omega; the differencing model has no q_omega (flat line). "
                          "Click the curve to set q_omega.")
        .arg(QString::fromStdString(criterionTitle(criterion)));
}

} // namespace

TuningView::TuningView(QWidget* parent)
    : QWidget(parent)
    , plot_(new TuningPlot)
    , criterion_(new QComboBox)
    , status_(new QLabel(QStringLiteral("no tuning yet: open or simulate a recording")))
    , meaning_(new QLabel)
    , useBest_(new QPushButton(QStringLiteral("Use best q_omega")))
    , tasks_(QStringLiteral("tuning")) {
    plot_->setTitle(QStringLiteral("Which q_omega?"));
    plot_->setEmptyText(QStringLiteral("no tuning yet"));
    criterion_->addItem(QStringLiteral("1-sigma error"),
                        static_cast<int>(TuningCriterion::ErrorStd));
    criterion_->addItem(QStringLiteral("RMS error"), static_cast<int>(TuningCriterion::ErrorRms));
    criterion_->setToolTip(QStringLiteral("the error the best q_omega minimises (with a "
                                          "reference; without one, the likelihood is used)"));
    useBest_->setEnabled(false);
    useBest_->setToolTip(QStringLiteral("set the filter panel's q_omega to the best one"));
    status_->setWordWrap(true);
    // Two lines whatever it says: a new text then never resizes (and replots) the plot.
    status_->setFixedHeight(2 * status_->fontMetrics().lineSpacing() + 2);
    meaning_->setWordWrap(true);

    auto* bar = new QHBoxLayout;
    bar->addWidget(status_, 1);
    bar->addWidget(new QLabel(QStringLiteral("criterion")));
    bar->addWidget(criterion_);
    bar->addWidget(useBest_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_, 1);
    layout->addWidget(meaning_);
    layout->addLayout(bar);

    connect(plot_, &TuningPlot::qOmegaClicked, this, &TuningView::choose);
    connect(useBest_, &QPushButton::clicked, this, [this] {
        if (shown_) {
            choose(shown_->best.qOmegaDegH);
        }
    });
    connect(criterion_, &QComboBox::currentIndexChanged, this, [this] {
        if (followed_) {
            follow(followed_);
        }
    });
}

TuningView::~TuningView() {
    if (cancel_) {
        *cancel_ = true; // the TaskThread waits for the run: let it stop at its next batch
    }
}

void TuningView::setErrorCriterion(TuningCriterion criterion) {
    criterion_->setCurrentIndex(criterion_->findData(static_cast<int>(criterion)));
}

QString TuningView::statusText() const {
    return status_->text();
}

TuningView::Key TuningView::keyOf(const FusionResult& result) const {
    const bool hasReference =
        !std::holds_alternative<ReferenceSignal::None>(result.resolvedReference.kind);
    const auto errorCriterion = static_cast<TuningCriterion>(criterion_->currentData().toInt());
    return {result.request.dataRevision, result.resolvedReference, result.request.statisticsSpan,
            hasReference ? errorCriterion : TuningCriterion::LogLikelihood};
}

void TuningView::follow(const FusionResultPtr& result) {
    if (!result) {
        return;
    }
    followed_ = result;
    setCurrentQOmega(result->request.qOmega);
    const Key key = keyOf(*result);
    criterion_->setEnabled(key.criterion != TuningCriterion::LogLikelihood);
    if (runningKey_ ? *runningKey_ == key : shownKey_ == key) {
        return; // on screen, or on its way
    }
    if (runningKey_) {
        *cancel_ = true;
    }
    start(result, key);
}

void TuningView::start(const FusionResultPtr& result, const Key& key) {
    const std::uint64_t run = ++run_;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    runningKey_ = key;
    progressShown_.invalidate();
    status_->setText(
        QStringLiteral("tuning q_omega over %1 samples ...")
            .arg(key.span ? key.span->count : result->request.recording->sampleCount()));
    TuningControl control;
    control.cancelled = [cancel = cancel_] { return cancel->load(); };
    control.progress = [this, run](int done, int total) {
        QMetaObject::invokeMethod(
            this, [this, run, done, total] { showProgress(run, done, total); },
            Qt::QueuedConnection);
    };
    tasks_.run(
        [result, key, control = std::move(control)] {
            TuningOutcome outcome;
            try {
                QOmegaTuningSpec spec(*result->request.array, result->request.options);
                spec.criterion = key.criterion;
                spec.span = key.span;
                spec.minQOmegaDegH = FilterPanel::kMinQOmega;
                spec.maxQOmegaDegH = FilterPanel::kMaxQOmega;
                outcome.tuning = tuneQOmega(*result->request.recording, result->resolvedReference,
                                            spec, control);
            } catch (const TuningCancelled&) {
                outcome.cancelled = true;
            } catch (const std::exception& error) {
                outcome.error = QString::fromUtf8(error.what());
            }
            return outcome;
        },
        [this, result, run, key](TuningOutcome outcome) {
            if (run != run_) {
                if (outcome.cancelled) {
                    emit superseded();
                }
                return; // a newer run is on its way
            }
            runningKey_.reset();
            shownKey_ = key;
            show(result, std::move(outcome));
        });
}

void TuningView::showProgress(std::uint64_t run, int done, int total) {
    constexpr qint64 kProgressIntervalMs = 250;
    if (run == run_ && runningKey_ &&
        (!progressShown_.isValid() || progressShown_.elapsed() >= kProgressIntervalMs)) {
        progressShown_.start();
        status_->setText(
            QStringLiteral("tuning q_omega: %1 of %2 filter runs ...").arg(done).arg(total));
    }
}

void TuningView::show(const FusionResultPtr& result, TuningOutcome outcome) {
    shown_ = std::move(outcome.tuning);
    note_.reset();
    if (!shown_) {
        plot_->clear();
        useBest_->setEnabled(false);
        meaning_->clear();
        status_->setText(outcome.cancelled ? QStringLiteral("tuning cancelled")
                                           : QStringLiteral("no tuning: %1").arg(outcome.error));
        emit computed();
        return;
    }
    note_ = bestQOmegaNote(*result, *shown_);
    meaning_->setText(meaningOf(shown_->criterion));
    useBest_->setEnabled(true);
    status_->setText(QStringLiteral("%1 samples: %2")
                         .arg(shown_->span.count)
                         .arg(QString::fromStdString(note_->text)));
    try {
        plot_->setCurve(curveOf(*shown_));
    } catch (const std::invalid_argument& error) {
        // An error of exactly 0 (a reference equal to the readings) has no log axis.
        plot_->clear();
        status_->setText(QStringLiteral("cannot plot the tuning: %1").arg(error.what()));
    }
    emit computed();
}

void TuningView::setCurrentQOmega(double qOmegaDegH) {
    plot_->setCurrentQOmega(qOmegaDegH);
}

void TuningView::choose(double qOmegaDegH) {
    emit qOmegaChosen(std::clamp(qOmegaDegH, FilterPanel::kMinQOmega, FilterPanel::kMaxQOmega));
}

} // namespace vgyro::ui
