#pragma once
// The offline flow: a recording from a file, a simulation or a session, loaded in the
// background, then filtered by the fusion worker whenever the model, q_omega, the reference or
// the zoomed span changes; each result goes to the plots, the Bode plot and the table.

#include "ui/controllers/fusion_flow.hpp"
#include "ui/session/session.hpp"
#include "ui/source/loaded_source.hpp"
#include "ui/threads/task_thread.hpp"

#include <cstdint>
#include <memory>
#include <optional>

namespace vgyro::ui {

class FusionController;

class OfflineController : public FusionFlow {
    Q_OBJECT
public:
    OfflineController(const FlowViews& views, QObject* parent);
    ~OfflineController() override;

    // Brings the origin in off the GUI thread (a newer load supersedes a running one); then
    // sourceLoaded, or loadFailed with the previous source kept. With a session, its
    // parameters and view are applied to the new source.
    void load(const SourceOrigin& origin, const QString& what,
              std::optional<Session> session = std::nullopt);
    // Cancels a running load (closing the window).
    void cancelLoad();

    void modelChanged() override;
    void tuningChanged() override;
    void timeRangeChanged(double t0S, double t1S) override;
    FusionResultPtr lastResult() const override { return lastResult_; }
    QString sourceTitle() const override { return source_ ? source_->title : QString(); }
    std::optional<SampleSpan> viewedSpan() const override { return statisticsSpan_; }

    const std::optional<LoadedSource>& source() const { return source_; }
    bool isBusy() const; // loading or filtering
    // Requests the fusion worker has started to compute (see FusionController).
    std::uint64_t fusionRunCount() const;

signals:
    // A new source is shown (its raw channels), or a load failed.
    void sourceLoaded();
    void loadFailed(const QString& message);
    // Parameters (of a session, of a file's header) that do not fit the data.
    void problem(const QString& title, const QString& text);

private:
    void apply(LoadedSource source, const Session* session);
    void requestFusion();
    void showResult(const FusionResultPtr& result);
    QString describeSource() const;

    FusionController* fusion_;
    TaskThread loader_;
    std::optional<LoadedSource> source_;
    std::shared_ptr<LoadProgress> loadProgress_; // of the running load, if any
    std::uint64_t dataRevision_ = 0;
    std::optional<SampleSpan> statisticsSpan_;
    FusionResultPtr lastResult_;
    std::optional<TimeRange> pendingView_; // from a session, applied after the first result
};

} // namespace vgyro::ui
