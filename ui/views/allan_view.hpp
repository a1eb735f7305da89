#pragma once
// The Allan tab: the overlapping Allan deviation of every gyro, of their mean and of both
// fused outputs, with error bars, the fitted ARW/RRW lines and their regions (drag a region's
// edges to refit), a table of ARW, RRW and bias instability per channel, and "Apply to array
// model" to feed the fitted noise to the filters. Computed in the background.

#include "core/analysis/allan.hpp"
#include "core/analysis/noise_fit.hpp"
#include "core/pipeline/fusion_result.hpp"
#include "ui/threads/task_thread.hpp"

#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace vgyro::ui {

class AllanPlot;

// What an Allan run gives back: the curves with their fits, or why there are none.
struct AllanOutcome {
    std::vector<ChannelAllanCurve> curves;
    std::vector<NoiseFit> fits;
    int gyroCount = 0;
    std::optional<Eigen::MatrixXd> correlation; // ARW correlation of the gyros, if valid
    QString error;
};

// The recording's own curves (every gyro, then their mean), their fits and the ARW
// correlation: they do not depend on the filters, so one run serves every q_omega.
struct AllanChannels {
    std::weak_ptr<const Recording> recording; // weak: a replaced recording is freed
    std::vector<ChannelAllanCurve> curves;
    std::vector<NoiseFit> fits;
    std::optional<Eigen::MatrixXd> correlation;
    QString error;
};

class AllanView : public QWidget {
    Q_OBJECT
public:
    explicit AllanView(QWidget* parent = nullptr);
    ~AllanView() override;

    // Starts the channel curves of a recording (while its filters run); nothing when they
    // are done or under way for it. A newer recording or result supersedes a queued one.
    void prepare(const std::shared_ptr<const Recording>& recording);
    // Computes the curves of the result's recording (kept from prepare() or an earlier result
    // of the same recording) and of its two fused estimates (the direct model's at the
    // result's q_omega and the differencing model's).
    void compute(const FusionResultPtr& result);
    // compute() for the result when its data or q_omega differ from the last one followed
    // (the curves cost a second on long records); nothing for a null result.
    void follow(const FusionResultPtr& result);
    bool isComputing() const;
    AllanPlot* plot() const { return plot_; }
    // The table's bias instability cell of a curve without an inner minimum; its tool tip
    // says at which end of the tau range the curve's lowest point lies.
    static constexpr const char* kNoFlatRegion = "no flat region";
    static constexpr int kBiasInstabilityColumn = 3;
    const AllanOutcome& outcome() const { return outcome_; }
    // The channel part of the outcome (null before the first run), kept across q_omega.
    const std::shared_ptr<const AllanChannels>& channels() const { return channels_; }

signals:
    // "Apply to array model": the fitted noise of each gyro in data-sheet units (an RRW is
    // empty when the curve shows no +1/2 region: keep the model's), and the ARW correlation
    // when the user asked for it.
    void applyRequested(const std::vector<double>& arwDegPerSqrtHour,
                        const std::vector<std::optional<double>>& rrwDegPerHourPerSqrtHour,
                        const std::optional<Eigen::MatrixXd>& correlation);
    void computed();

private:
    // The data revision and q_omega of the last result followed.
    std::optional<std::pair<std::uint64_t, double>> follows_;
    // What is asked for: the newest recording and, once its filters ran, its result.
    struct Wanted {
        std::shared_ptr<const Recording> recording;
        FusionResultPtr result;
    };
    bool hasChannelsOf(const std::shared_ptr<const Recording>& recording) const;
    void start();
    void showOutcome();
    void fillTable();
    void refit(int channel, int term, const TauBounds& bounds);
    void apply();

    AllanPlot* plot_;
    QTableWidget* table_;
    QLabel* status_;
    QPushButton* apply_;
    QCheckBox* withCorrelation_;
    TaskThread tasks_;
    Wanted wanted_;
    bool running_ = false;
    FusionResultPtr shown_; // the result outcome_ belongs to
    std::shared_ptr<const AllanChannels> channels_;
    AllanOutcome outcome_;
    std::vector<NoiseFitOptions> fitOptions_; // per channel: dragged regions
};

} // namespace vgyro::ui
