#pragma once
// The Tuning tab: which q_omega? With a reference, the direct model's 1-sigma (or RMS) error
// against q_omega over the zoomed span, the differencing model's as a flat line and the best
// q_omega marked; without one, the log-likelihood of the readings against q_omega and its
// maximum. Click the curve to set q_omega there, or "Use best q_omega". Computed in the
// background: a newer request cancels a running one, and so does closing.

#include "core/analysis/q_omega_tuning.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "core/pipeline/statistics_note.hpp"
#include "ui/threads/task_thread.hpp"

#include <QElapsedTimer>
#include <QWidget>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;

namespace vgyro::ui {

class TuningPlot;

// What one tuning run gives back: the tuning, or why there is none.
struct TuningOutcome {
    std::optional<QOmegaTuning> tuning;
    bool cancelled = false;
    QString error;
};

class TuningView : public QWidget {
    Q_OBJECT
public:
    explicit TuningView(QWidget* parent = nullptr);
    ~TuningView() override; // cancels a running tuning before waiting for it

    // Tunes for the result's data, reference and span (by the chosen error with a reference,
    // by likelihood without) unless the tuning shown or running is for those already; a
    // running tuning for anything else is cancelled.
    void follow(const FusionResultPtr& result);
    void setCurrentQOmega(double qOmegaDegH);
    // With a reference: minimise the 1-sigma error (ErrorStd) or the RMS error (ErrorRms).
    void setErrorCriterion(TuningCriterion criterion);

    bool isComputing() const { return tasks_.busy(); }
    TuningPlot* plot() const { return plot_; }
    // The tuning on screen and the note it makes for the statistics of its data.
    const std::optional<QOmegaTuning>& tuning() const { return shown_; }
    const std::optional<StatisticsNote>& note() const { return note_; }
    // The status line (progress, the best q_omega, errors).
    QString statusText() const;

signals:
    // The user clicked the curve or "Use best q_omega" [deg/h].
    void qOmegaChosen(double qOmegaDegH);
    // A tuning (or why there is none) is on screen.
    void computed();
    // A running tuning stopped because a newer request came.
    void superseded();

private:
    // What a run is for; equal keys give equal tunings.
    struct Key {
        std::uint64_t dataRevision = 0;
        ReferenceSignal reference = ReferenceSignal::none();
        std::optional<SampleSpan> span;
        TuningCriterion criterion = TuningCriterion::ErrorStd;
        bool operator==(const Key&) const = default;
    };
    Key keyOf(const FusionResult& result) const;
    void start(const FusionResultPtr& result, const Key& key);
    void show(const FusionResultPtr& result, TuningOutcome outcome);
    void showProgress(std::uint64_t run, int done, int total);
    void choose(double qOmegaDegH);

    TuningPlot* plot_;
    QComboBox* criterion_;
    QLabel* status_;
    // When the status line last showed the progress: a few times a second, since a new
    // text lays the tab out again.
    QElapsedTimer progressShown_;
    QLabel* meaning_;
    QPushButton* useBest_;
    FusionResultPtr followed_;                  // the last result asked for
    std::optional<Key> runningKey_;             // of the newest run started, until it ends
    std::optional<Key> shownKey_;               // of the tuning on screen
    std::shared_ptr<std::atomic<bool>> cancel_; // of the newest run
    std::uint64_t run_ = 0;                     // the newest run's number
    std::optional<QOmegaTuning> shown_;
    std::optional<StatisticsNote> note_;
    TaskThread tasks_; // last: destroyed (and waited for) first
};

} // namespace vgyro::ui
