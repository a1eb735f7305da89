#include "ui/views/allan_view.hpp"

#include "core/analysis/fused_allan.hpp"
#include "ui/plots/allan_plot.hpp"
#include "ui/plots/plot_style.hpp"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace vgyro::ui {

namespace {

QColor channelColor(const std::string& label, int index, int gyroCount) {
    if (label == kMeanOfGyrosLabel) {
        return PlotStyle::roleColor(SeriesRole::MeanOfGyros);
    }
    if (label == kDirectFusedLabel) {
        return PlotStyle::roleColor(SeriesRole::Direct);
    }
    if (label == kDifferencingFusedLabel) {
        return PlotStyle::roleColor(SeriesRole::Differencing);
    }
    return PlotStyle::channelColor(index < gyroCount ? index : 0);
}

std::shared_ptr<const AllanChannels>
computeChannels(const std::shared_ptr<const Recording>& recording) {
    auto channels = std::make_shared<AllanChannels>();
    channels->recording = recording;
    try {
        channels->curves = recordingAllanCurves(*recording);
        for (const ChannelAllanCurve& channel : channels->curves) {
            channels->fits.push_back(fitNoise(channel.curve));
        }
        try {
            channels->correlation = arwCorrelation(*recording);
        } catch (const std::invalid_argument&) {
            // Not a valid correlation (e.g. identical channels): offer none.
        }
    } catch (const std::exception& error) {
        channels->curves.clear();
        channels->fits.clear();
        channels->error = QString::fromUtf8(error.what());
    }
    return channels;
}

// The recording's curves, then those of the result's own estimates (the filters ran once,
// for the plots), with their fits.
AllanOutcome computeAllan(const FusionResult& result, const AllanChannels& channels) {
    AllanOutcome outcome;
    outcome.gyroCount = result.request.recording->gyroCount();
    if (!channels.error.isEmpty()) {
        outcome.error = channels.error;
        return outcome;
    }
    try {
        std::vector<ChannelAllanCurve> fused;
        appendFusedAllanCurves(fused, *result.directDps, *result.differencingDps,
                               result.request.recording->fsHz);
        outcome.curves = channels.curves;
        outcome.fits = channels.fits;
        for (ChannelAllanCurve& channel : fused) {
            outcome.fits.push_back(fitNoise(channel.curve));
            outcome.curves.push_back(std::move(channel));
        }
        outcome.correlation = channels.correlation;
    } catch (const std::exception& error) {
        outcome.curves.clear();
        outcome.fits.clear();
        outcome.error = QString::fromUtf8(error.what());
    }
    return outcome;
}

QString figure(const std::optional<double>& value, int digits = 4) {
    return value ? QString::number(*value, 'g', digits) : QStringLiteral("-");
}

// Why a curve gives no bias instability: its lowest point is at an end of the tau range, so
// the flat region (the minimum) is not inside the curve.
QString noFlatRegionReason(const AllanCurve& curve) {
    if (curve.adevDps.size() < 3) {
        return QStringLiteral("too few tau points for a minimum");
    }
    const auto lowest = std::min_element(curve.adevDps.begin(), curve.adevDps.end());
    const auto at = static_cast<std::size_t>(lowest - curve.adevDps.begin());
    return at + 1 == curve.adevDps.size()
               ? QStringLiteral("still falling at the longest tau (%1 s): the record is too "
                                "short to reach the flat region")
                     .arg(curve.tauS[at], 0, 'g', 3)
               : QStringLiteral("rising from the shortest tau (%1 s): the flat region lies "
                                "at shorter tau")
                     .arg(curve.tauS[at], 0, 'g', 3);
}

} // namespace

AllanView::AllanView(QWidget* parent)
    : QWidget(parent)
    , plot_(new AllanPlot)
    , table_(new QTableWidget(0, 6))
    , status_(new QLabel)
    , apply_(new QPushButton(QStringLiteral("Apply to array model")))
    , withCorrelation_(new QCheckBox(QStringLiteral("with the ARW correlation")))
    , tasks_(QStringLiteral("allan")) {
    plot_->setTitle(QStringLiteral("Allan deviation"));
    plot_->setEmptyText(QStringLiteral("no Allan curves yet: they need a static recording"));
    table_->setHorizontalHeaderLabels(
        {QStringLiteral("channel"), QStringLiteral("ARW [deg/sqrt(h)]"),
         QStringLiteral("RRW [deg/h/sqrt(h)]"), QStringLiteral("bias instability [deg/h]"),
         QStringLiteral("ARW region tau [s]"), QStringLiteral("RRW region tau [s]")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    apply_->setEnabled(false);
    apply_->setToolTip(
        QStringLiteral("set the array model's ARW and RRW of every gyro from the fits above"));
    status_->setWordWrap(true);

    auto* bar = new QHBoxLayout;
    bar->addWidget(status_, 1);
    bar->addWidget(withCorrelation_);
    bar->addWidget(apply_);
    auto* lower = new QWidget;
    auto* lowerLayout = new QVBoxLayout(lower);
    lowerLayout->setContentsMargins(0, 0, 0, 0);
    lowerLayout->addLayout(bar);
    lowerLayout->addWidget(table_);
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(plot_);
    splitter->addWidget(lower);
    splitter->setStretchFactor(0, 3);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter);

    connect(plot_, &AllanPlot::fitRegionChanged, this,
            [this](int channel, NoiseTerm term, TauBounds bounds) {
                refit(channel, term == NoiseTerm::Arw ? 0 : 1, bounds);
            });
    connect(plot_, &AllanPlot::activeChannelChanged, table_, &QTableWidget::selectRow);
    connect(table_, &QTableWidget::cellClicked, plot_,
            [this](int row, int) { plot_->setActiveChannel(row); });
    connect(apply_, &QPushButton::clicked, this, &AllanView::apply);
}

AllanView::~AllanView() = default;

bool AllanView::hasChannelsOf(const std::shared_ptr<const Recording>& recording) const {
    // By owner, not address: a freed recording's address may come back for a new one.
    return channels_ && !channels_->recording.owner_before(recording) &&
           !recording.owner_before(channels_->recording);
}

void AllanView::prepare(const std::shared_ptr<const Recording>& recording) {
    if (!recording || wanted_.recording == recording) {
        return;
    }
    wanted_ = {recording, nullptr};
    start();
}

void AllanView::compute(const FusionResultPtr& result) {
    wanted_ = {result->request.recording, result};
    start();
}

// One run at a time: a request made while one runs waits for it, and only the newest runs.
void AllanView::start() {
    const Wanted wanted = wanted_;
    const bool needsChannels = !hasChannelsOf(wanted.recording);
    if (running_ || (!needsChannels && (!wanted.result || wanted.result == shown_))) {
        return;
    }
    running_ = true;
    if (wanted.result) {
        status_->setText(QStringLiteral("computing the Allan deviation of %1 samples ...")
                             .arg(wanted.recording->sampleCount()));
    }
    struct Run {
        std::shared_ptr<const AllanChannels> channels;
        std::optional<AllanOutcome> outcome;
    };
    tasks_.run(
        [wanted, channels = needsChannels ? nullptr : channels_] {
            Run run{channels ? channels : computeChannels(wanted.recording), std::nullopt};
            if (wanted.result) {
                run.outcome = computeAllan(*wanted.result, *run.channels);
            }
            return run;
        },
        [this, wanted](Run run) {
            running_ = false;
            channels_ = std::move(run.channels);
            if (run.outcome) {
                outcome_ = std::move(*run.outcome);
                shown_ = wanted.result;
            }
            if (wanted_.recording != wanted.recording || wanted_.result != wanted.result) {
                start(); // asked for while this one ran: the newest wins
                return;
            }
            if (run.outcome) {
                showOutcome();
            }
        });
}

void AllanView::follow(const FusionResultPtr& result) {
    if (!result) {
        return;
    }
    const std::pair key{result->request.dataRevision, result->request.qOmega};
    if (follows_ != key) {
        follows_ = key;
        compute(result);
    }
}

bool AllanView::isComputing() const {
    return running_ || (wanted_.result && wanted_.result != shown_);
}

void AllanView::showOutcome() {
    fitOptions_.assign(outcome_.curves.size(), NoiseFitOptions{});
    std::vector<AllanChannel> channels;
    for (std::size_t i = 0; i < outcome_.curves.size(); ++i) {
        const ChannelAllanCurve& c = outcome_.curves[i];
        channels.push_back({QString::fromStdString(c.label), c.curve, outcome_.fits[i],
                            channelColor(c.label, static_cast<int>(i), outcome_.gyroCount)});
    }
    plot_->setChannels(std::move(channels));
    fillTable();
    apply_->setEnabled(!outcome_.curves.empty());
    withCorrelation_->setEnabled(outcome_.correlation.has_value());
    status_->setText(outcome_.error.isEmpty()
                         ? QStringLiteral("ARW read at tau = 1 s on the -1/2 line, RRW at 3 s on "
                                          "the +1/2 line; drag a shaded region's edge to refit")
                         : QStringLiteral("no Allan curves: %1").arg(outcome_.error));
    emit computed();
}

void AllanView::fillTable() {
    table_->setRowCount(static_cast<int>(outcome_.curves.size()));
    for (int row = 0; row < table_->rowCount(); ++row) {
        const auto i = static_cast<std::size_t>(row);
        const NoiseFit& fit = outcome_.fits[i];
        const auto region = [](const auto& term) {
            return term ? QStringLiteral("%1 .. %2 (%3 points)")
                              .arg(term->region.minTauS, 0, 'g', 3)
                              .arg(term->region.maxTauS, 0, 'g', 3)
                              .arg(term->region.pointCount)
                        : QStringLiteral("no region");
        };
        const QStringList cells = {
            QString::fromStdString(outcome_.curves[i].label),
            figure(fit.arw ? std::optional(fit.arw->arwDegPerSqrtHour) : std::nullopt),
            figure(fit.rrw ? std::optional(fit.rrw->rrwDegPerHourPerSqrtHour) : std::nullopt),
            fit.biasInstability ? figure(fit.biasInstability->biasInstabilityDegPerHour)
                                : QString::fromLatin1(kNoFlatRegion),
            region(fit.arw),
            region(fit.rrw)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setTextAlignment(c == 0 ? Qt::AlignLeft | Qt::AlignVCenter
                                          : Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, c, item);
        }
        if (!fit.biasInstability) {
            table_->item(row, kBiasInstabilityColumn)
                ->setToolTip(noFlatRegionReason(outcome_.curves[i].curve));
        }
    }
}

void AllanView::refit(int channel, int term, const TauBounds& bounds) {
    const auto i = static_cast<std::size_t>(channel);
    if (i >= outcome_.curves.size()) {
        return;
    }
    NoiseFitOptions options = fitOptions_[i];
    (term == 0 ? options.arwRegion : options.rrwRegion) = bounds;
    try {
        outcome_.fits[i] = fitNoise(outcome_.curves[i].curve, options);
        fitOptions_[i] = options;
        plot_->setFit(channel, outcome_.fits[i]);
        fillTable();
    } catch (const std::invalid_argument& error) {
        status_->setText(QStringLiteral("refit: %1").arg(QString::fromUtf8(error.what())));
    }
}

void AllanView::apply() {
    std::vector<double> arw;
    std::vector<std::optional<double>> rrw;
    for (int g = 0; g < outcome_.gyroCount; ++g) {
        const NoiseFit& fit = outcome_.fits.at(static_cast<std::size_t>(g));
        if (!fit.arw) {
            status_->setText(
                QStringLiteral("gyro %1 has no ARW region: drag one on the plot").arg(g + 1));
            return;
        }
        arw.push_back(fit.arw->arwDegPerSqrtHour);
        rrw.push_back(fit.rrw ? std::optional(fit.rrw->rrwDegPerHourPerSqrtHour) : std::nullopt);
    }
    const bool allRrw =
        std::all_of(rrw.begin(), rrw.end(), [](const auto& v) { return v.has_value(); });
    status_->setText(allRrw ? QStringLiteral("applied to the array model")
                            : QStringLiteral("applied; gyros without a +1/2 region keep their RRW "
                                             "(the record is too short to show the drift)"));
    emit applyRequested(arw, rrw,
                        withCorrelation_->isChecked() ? outcome_.correlation : std::nullopt);
}

} // namespace vgyro::ui
