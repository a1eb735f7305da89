#pragma once
// Runs both fusion models over a recording and tabulates them like the paper's Tables
// 2-5: one row per q_omega of the direct model, the differencing model, every gyro, their
// average and the plain mean of the gyros (the baseline every fused result must beat).

#include "core/analysis/statistics.hpp"
#include "core/filters/filter_options.hpp"
#include "core/filters/fusion_filter.hpp"
#include "core/io/table.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// Runs a filter over a whole recording from its current state.
Eigen::VectorXd runFilter(FusionFilter& filter, const Recording& recording);

// The samples of a span, with their time stamps and reference.
Recording slice(const Recording& recording, const SampleSpan& span);

struct FusionReportSpec {
    GyroArrayModel array;
    FilterOptions options;
    ReferenceSignal reference;
    std::vector<double> qOmegas;    // one direct row each
    std::optional<SampleSpan> span; // statistics over this span only (filters run over all)
};

struct FusionReport {
    std::vector<EstimateRow> rows;
    std::vector<std::optional<double>> bandwidthHz; // per row: discrete -3 dB bandwidth
    std::vector<bool> bandwidthConverged;           // per row: false if its gain did not
    bool hasReference = false;
    bool differencingIsPlainMean = false; // docs/model.md: equal RRW -> exactly the mean
    std::vector<std::string> notes;       // what the reader should know about the numbers
};

FusionReport fusionReport(const Recording& recording, const FusionReportSpec& spec);

// The direct model's discrete -3 dB bandwidth; converged is false (and hz empty) when the
// covariance recursion does not converge within the computation's sample budget.
struct DirectBandwidth {
    std::optional<double> hz;
    bool converged = true;
};
DirectBandwidth directBandwidth(const GyroArrayModel& array, double qOmega,
                                const FilterOptions& options);

// A FusionReport assembled row by row from estimates the caller already has, so that a
// caller keeping them (the GUI re-runs only the direct model when q_omega moves, and
// nothing when only the span moves) pays for the statistics alone. Estimates cover the
// whole recording; the statistics cover the span. The recording must outlive the builder;
// copies of a builder share what they computed from it (a base to add estimates to).
class FusionReportBuilder {
public:
    // Throws std::invalid_argument when the recording is invalid, the span does not lie
    // inside it, or the reference cannot be evaluated (see referenceValues).
    // wholeReferenceDps, when given, holds the reference's values over the whole recording
    // (a caller's shared copy): a whole-recording span uses it instead of evaluating its own.
    FusionReportBuilder(const Recording& recording, const ReferenceSignal& reference,
                        const std::optional<SampleSpan>& span,
                        std::shared_ptr<const Eigen::VectorXd> wholeReferenceDps = nullptr);

    // Throws std::invalid_argument when an estimate's length is not the recording's.
    void addDirect(double qOmega, const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                   const DirectBandwidth& bandwidth);
    void addDifferencing(const Eigen::Ref<const Eigen::VectorXd>& estimateDps);
    // The adaptive direct model: no q_omega of its own and no bandwidth (not a linear filter).
    void addAdaptive(const Eigen::Ref<const Eigen::VectorXd>& estimateDps);

    // The row of an estimate over the span, without adding it: a caller keeps the rows of
    // estimates that do not change (the differencing model's while q_omega moves) or makes
    // them on other threads (it only reads the builder). Throws as addDirect.
    EstimateRow describe(std::string label, std::optional<double> qOmega,
                         const Eigen::Ref<const Eigen::VectorXd>& estimateDps) const;
    // The same as the add* above, with a row made by describe() of this builder (or a copy).
    void addDirect(EstimateRow row, const DirectBandwidth& bandwidth);
    void addDifferencing(EstimateRow row);
    void addAdaptive(EstimateRow row);
    // The rows added, then the individual gyros' rows and the notes for this array.
    FusionReport finish(const GyroArrayModel& array) const;

private:
    void addRow(EstimateRow row, std::optional<double> bandwidthHz);

    const Recording* recording_;
    ReferenceSignal reference_;
    SampleSpan span_;
    // Over the span, shared by copies of the builder; null without a reference.
    std::shared_ptr<const Eigen::VectorXd> referenceDps_;
    ReferenceValuesRef referenceRef() const;
    std::vector<EstimateRow> individual_;
    NoiseBaseline baseline_;
    FusionReport report_;
    bool bandwidthsConverged_ = true;
    bool hasAdaptive_ = false;
};

// The report as a table; provenance lines go in its comments.
Table fusionTable(const FusionReport& report, const std::string& title,
                  const std::vector<std::string>& provenance);

} // namespace vgyro
