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

AllanOutcome computeAllan(const FusionResult& result) {
    AllanOutcome outcome;
    try {
        const Recording& recording = *result.request.recording;
        outcome.gyroCount = recording.gyroCount();
        // The fused curves of the result's own estimates: the filters ran once, for the plots.
        outcome.curves = recordingAllanCurves(recording);
        appendFusedAllanCurves(outcome.curves, *result.directDps, *result.differencingDps,
                               recording.fsHz);
        for (const ChannelAllanCurve& channel : outcome.curves) {
            outcome.fits.push_back(fitNoise(channel.curve));
        }
        try {
            outcome.correlation = arwCorrelation(recording);
        } catch (const std::invalid_argument&) {
            // Not a valid correlation (e.g. identical channels): offer none.
        }
    } catch (const std::exception& error) {
        outcome.curves.clear();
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

void AllanView::compute(const FusionResultPtr& result) {
    if (tasks_.busy()) {
        pending_ = result; // the newest wins once the running one is done
        return;
    }
    status_->setText(QStringLiteral("computing the Allan deviation of %1 samples ...")
                         .arg(result->request.recording->sampleCount()));
    tasks_.run([result] { return computeAllan(*result); },
               [this](AllanOutcome outcome) {
                   outcome_ = std::move(outcome);
                   if (pending_) {
                       compute(std::exchange(pending_, nullptr));
                       return;
                   }
                   showOutcome();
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
    return tasks_.busy() || pending_ != nullptr;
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
