#include "ui/views/sweep_dialog.hpp"

#include "core/pipeline/result_files.hpp"
#include "core/pipeline/sweep.hpp"
#include "ui/source/remembered_folder.hpp"
#include "ui/views/table_model.hpp"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollBar>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace vgyro::ui {

SweepDialog::SweepDialog(FusionRequest request, QString sourceTitle, QWidget* parent)
    : QDialog(parent)
    , request_(std::move(request))
    , sourceTitle_(std::move(sourceTitle))
    , qList_(new QLineEdit(defaultQOmegaList()))
    , run_(new QPushButton(QStringLiteral("Run")))
    , cancel_(new QPushButton(QStringLiteral("Cancel")))
    , progressBar_(new QProgressBar)
    , view_(new QTableView)
    , model_(new TableModel(this))
    , status_(new QLabel)
    , tasks_(QStringLiteral("sweep")) {
    setWindowTitle(QStringLiteral("q_omega sweep - %1").arg(sourceTitle_));
    qList_->setToolTip(QStringLiteral("q_omega values [deg/h], separated by commas or blanks"));
    view_->setModel(model_);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->verticalHeader()->hide();
    status_->setWordWrap(true);
    cancel_->setEnabled(false);
    auto* exportCsv = new QPushButton(QStringLiteral("Export CSV..."));
    auto* exportMarkdown = new QPushButton(QStringLiteral("Export Markdown..."));

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(QStringLiteral("q_omega [deg/h]")));
    top->addWidget(qList_, 1);
    top->addWidget(run_);
    top->addWidget(cancel_);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(progressBar_, 1);
    bottom->addWidget(exportCsv);
    bottom->addWidget(exportMarkdown);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(status_);
    layout->addLayout(bottom);
    resize(1000, 420);

    connect(run_, &QPushButton::clicked, this, &SweepDialog::start);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (progress_) {
            progress_->cancel = true;
        }
    });
    connect(exportCsv, &QPushButton::clicked, this, [this] { exportTable(false); });
    connect(exportMarkdown, &QPushButton::clicked, this, [this] { exportTable(true); });
    auto* ticker = new QTimer(this);
    connect(ticker, &QTimer::timeout, this, [this] {
        if (progress_) {
            progressBar_->setValue(progress_->done);
        }
    });
    ticker->start(100);
}

SweepDialog::~SweepDialog() {
    if (progress_) {
        progress_->cancel = true; // tasks_ waits for the run to stop
    }
}

QString SweepDialog::defaultQOmegaList() {
    return QStringLiteral("1e10, 1e8, 1e6, 1e5, 1e4, 1e3");
}

std::vector<double> SweepDialog::parseQOmegaList(const QString& text) {
    std::vector<double> values;
    for (const QString& item :
         text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double q = item.toDouble(&ok);
        if (!ok || !(q > 0.0) || !std::isfinite(q)) {
            throw std::invalid_argument("'" + item.toStdString() + "' is not a q_omega > 0");
        }
        values.push_back(q);
    }
    if (values.empty()) {
        throw std::invalid_argument("no q_omega values");
    }
    return values;
}

void SweepDialog::setQOmegaList(const QString& text) {
    qList_->setText(text);
}

bool SweepDialog::isRunning() const {
    return tasks_.busy();
}

void SweepDialog::start() {
    if (isRunning()) {
        return;
    }
    std::vector<double> qOmegas;
    try {
        qOmegas = parseQOmegaList(qList_->text());
    } catch (const std::invalid_argument& error) {
        status_->setText(QStringLiteral("q_omega list: %1").arg(QString::fromUtf8(error.what())));
        return;
    }
    total_ = static_cast<int>(qOmegas.size()) + (request_.adaptive ? 2 : 1);
    progressBar_->setRange(0, total_);
    progressBar_->setValue(0);
    progress_ = std::make_shared<Progress>();
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    status_->setText(QStringLiteral("running ..."));

    const auto progress = progress_;
    tasks_.run(
        [request = request_, qOmegas, title = sourceTitle_.toStdString(), progress]() -> Outcome {
            try {
                return {sweepTable(
                            request, qOmegas, title,
                            [&progress] { return progress->cancel.load(); },
                            [&progress] { ++progress->done; }),
                        {}};
            } catch (const std::exception& error) {
                // A cancel arrives as FusionSuperseded, a bad input as invalid_argument.
                return {std::nullopt, QString::fromUtf8(error.what())};
            }
        },
        [this](Outcome outcome) { onFinished(std::move(outcome)); });
}

void SweepDialog::onFinished(Outcome outcome) {
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    if (!outcome.table) {
        const bool cancelled = progress_ && progress_->cancel;
        status_->setText(cancelled ? QStringLiteral("cancelled")
                                   : QStringLiteral("failed: %1").arg(outcome.error));
        emit finished(false);
        return;
    }
    progressBar_->setValue(total_);
    model_->setTable(std::move(*outcome.table));
    fitWidthToTable();
    QStringList notes;
    for (const std::string& comment : model_->table()->comments()) {
        if (comment.starts_with("note: ")) {
            notes << QString::fromStdString(comment);
        }
    }
    status_->setText(notes.join(QLatin1Char('\n')));
    emit finished(true);
}

void SweepDialog::fitWidthToTable() {
    view_->resizeColumnsToContents();
    // Every column in view without scrolling sideways, up to the screen's width.
    const int tableWidth = view_->horizontalHeader()->length() + 2 * view_->frameWidth() +
                           view_->verticalScrollBar()->sizeHint().width();
    const int chrome = width() - view_->width();
    int wanted = std::max(width(), tableWidth + chrome);
    if (const QScreen* screen = this->screen()) {
        wanted = std::min(wanted, screen->availableGeometry().width());
    }
    resize(wanted, height());
}

void SweepDialog::exportTable(bool markdown) {
    if (!model_->table()) {
        return;
    }
    const QString path = QFileDialog::getSaveFileName(
        this, QStringLiteral("Export the sweep"),
        exportFolder().pathFor(markdown ? QStringLiteral("sweep.md") : QStringLiteral("sweep.csv")),
        markdown ? QStringLiteral("Markdown (*.md)") : QStringLiteral("CSV (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    exportFolder().remember(path);
    try {
        markdown ? writeTableMarkdown(path.toStdString(), *model_->table())
                 : writeTableCsv(path.toStdString(), *model_->table());
    } catch (const std::exception& error) {
        QMessageBox::warning(this, QStringLiteral("Cannot export the sweep"),
                             QString::fromUtf8(error.what()));
    }
}

} // namespace vgyro::ui
