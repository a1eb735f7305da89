#pragma once
// The q_omega sweep: the statistics table for a list of q_omega values (the paper's by
// default), each with its bandwidth, computed in the background with a progress bar and a
// cancel button; exported as CSV or Markdown. The dialog widens to its table's columns.

#include "core/io/table.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "ui/threads/task_thread.hpp"

#include <QDialog>
#include <atomic>
#include <memory>
#include <optional>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace vgyro::ui {

class TableModel;

class SweepDialog : public QDialog {
    Q_OBJECT
public:
    // The recording, array, options, reference and span of `request`; its q_omega is not used.
    SweepDialog(FusionRequest request, QString sourceTitle, QWidget* parent = nullptr);
    ~SweepDialog() override;

    // Parses "1e10, 1e8 1e6" (commas or blanks); throws std::invalid_argument naming the
    // item that is not a number > 0.
    static std::vector<double> parseQOmegaList(const QString& text);
    // The paper's Table 5 values.
    static QString defaultQOmegaList();

    void setQOmegaList(const QString& text);
    void start();
    const TableModel* tableModel() const { return model_; }
    bool isRunning() const;

signals:
    void finished(bool completed);

private:
    struct Progress {
        std::atomic<int> done{0};
        std::atomic<bool> cancel{false};
    };
    struct Outcome {
        std::optional<Table> table;
        QString error; // when there is no table: why (or that it was cancelled)
    };
    void onFinished(Outcome outcome);
    void exportTable(bool markdown);
    // Widens the dialog to show every column of the table (up to the screen's width).
    void fitWidthToTable();

    FusionRequest request_;
    QString sourceTitle_;
    QLineEdit* qList_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progressBar_;
    QTableView* view_;
    TableModel* model_;
    QLabel* status_;
    std::shared_ptr<Progress> progress_;
    TaskThread tasks_;
    int total_ = 0;
};

} // namespace vgyro::ui
