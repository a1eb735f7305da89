#include "core/analysis/fusion_report.hpp"

#include "core/analysis/frequency_response.hpp"
#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/model/huge_pages.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vgyro {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

Table::Cell optionalCell(const std::optional<double>& value) {
    return value ? Table::Cell(*value) : Table::Cell(kNoValue);
}

// The two reasons a bandwidth is missing: a filter whose |H| stays above half power up to
// Nyquist, and a row that is no filter (the gyros, their mean).
const char* const kAboveNyquist = "> Nyquist";
const char* const kNotApplicable = "n/a";
const char* const kNotConverged = "not converged";

Table::Cell bandwidthCell(const EstimateRow& row, const std::optional<double>& bandwidthHz,
                          bool converged) {
    if (bandwidthHz) {
        return *bandwidthHz;
    }
    if (!converged) {
        return Table::NoValue{kNotConverged};
    }
    const bool filter = row.qOmega.has_value() || row.label == "differencing";
    return Table::NoValue{filter ? kAboveNyquist : kNotApplicable};
}

} // namespace

Eigen::VectorXd runFilter(FusionFilter& filter, const Recording& recording) {
    Eigen::VectorXd estimate = hugePagedVector(recording.sampleCount());
    filter.process(recording.ratesDps, estimate);
    return estimate;
}

DirectBandwidth directBandwidth(const GyroArrayModel& array, double qOmega,
                                const FilterOptions& options) {
    // A missing figure must not cost the user the whole table.
    try {
        return {bandwidthHz(discreteDirectResponse(array, qOmega, options)), true};
    } catch (const std::runtime_error&) {
        return {std::nullopt, false};
    }
}

Recording slice(const Recording& recording, const SampleSpan& span) {
    Recording part;
    part.fsHz = recording.fsHz;
    part.timeS = recording.timeS.segment(span.first, span.count);
    part.ratesDps = recording.ratesDps.middleCols(span.first, span.count);
    if (recording.referenceDps) {
        part.referenceDps = recording.referenceDps->segment(span.first, span.count);
    }
    part.channelNames = recording.channelNames;
    part.provenance = recording.provenance;
    return part;
}

namespace {

SampleSpan checkedSpan(const Recording& recording, const std::optional<SampleSpan>& span) {
    recording.validate();
    const SampleSpan whole{0, recording.sampleCount()};
    if (!span) {
        return whole;
    }
    if (span->first < 0 || span->count < 2 || span->first + span->count > whole.count) {
        throw std::invalid_argument("the span (samples " + std::to_string(span->first) + " + " +
                                    std::to_string(span->count) + ") is not inside the " +
                                    std::to_string(whole.count) + " samples of the recording");
    }
    return *span;
}

} // namespace

FusionReportBuilder::FusionReportBuilder(const Recording& recording,
                                         const ReferenceSignal& reference,
                                         const std::optional<SampleSpan>& span,
                                         std::shared_ptr<const Eigen::VectorXd> wholeReferenceDps)
    : recording_(&recording)
    , reference_(reference)
    , span_(checkedSpan(recording, span)) {
    // The whole recording is used in place: a copy of an hour of data costs more than the
    // statistics themselves.
    const bool whole = span_.first == 0 && span_.count == recording.sampleCount();
    const Recording part = whole ? Recording{} : slice(recording, span_);
    const Recording& statistics = whole ? recording : part;
    if (whole && wholeReferenceDps) {
        if (wholeReferenceDps->size() != recording.sampleCount()) {
            throw std::invalid_argument(
                "the reference has " + std::to_string(wholeReferenceDps->size()) +
                " samples, the recording " + std::to_string(recording.sampleCount()));
        }
        referenceDps_ = std::move(wholeReferenceDps);
    } else if (auto values = referenceValues(reference, statistics)) {
        // A span's values evaluated over the span (not a segment of the whole), as they
        // always were: the figures keep their bits.
        referenceDps_ = std::make_shared<const Eigen::VectorXd>(std::move(*values));
    }
    individual_ = individualGyroRows(statistics, referenceRef(), reference);
    baseline_ = noiseBaseline(individual_);
    report_.hasReference = referenceDps_ != nullptr;
}

ReferenceValuesRef FusionReportBuilder::referenceRef() const {
    return referenceDps_ ? ReferenceValuesRef(*referenceDps_) : std::nullopt;
}

EstimateRow
FusionReportBuilder::describe(std::string label, std::optional<double> qOmega,
                              const Eigen::Ref<const Eigen::VectorXd>& estimateDps) const {
    if (estimateDps.size() != recording_->sampleCount()) {
        throw std::invalid_argument(
            "the " + label + " estimate has " + std::to_string(estimateDps.size()) +
            " samples, the recording " + std::to_string(recording_->sampleCount()));
    }
    // A stored time axis is copied for a span only, not for the whole recording.
    const TimeAxis& allS = recording_->timeS;
    std::optional<TimeAxis> spanS;
    if (span_.first != 0 || span_.count != allS.size()) {
        spanS = allS.segment(span_.first, span_.count);
    }
    return describeEstimate(std::move(label), qOmega, estimateDps.segment(span_.first, span_.count),
                            spanS ? *spanS : allS, referenceRef(), reference_, baseline_);
}

void FusionReportBuilder::addRow(EstimateRow row, std::optional<double> bandwidthHz) {
    report_.rows.push_back(std::move(row));
    report_.bandwidthHz.push_back(bandwidthHz);
    report_.bandwidthConverged.push_back(true);
}

void FusionReportBuilder::addDirect(double qOmega,
                                    const Eigen::Ref<const Eigen::VectorXd>& estimateDps,
                                    const DirectBandwidth& bandwidth) {
    addDirect(describe("direct", qOmega, estimateDps), bandwidth);
}

void FusionReportBuilder::addDirect(EstimateRow row, const DirectBandwidth& bandwidth) {
    addRow(std::move(row), bandwidth.hz);
    report_.bandwidthConverged.back() = bandwidth.converged;
    bandwidthsConverged_ = bandwidthsConverged_ && bandwidth.converged;
}

void FusionReportBuilder::addDifferencing(const Eigen::Ref<const Eigen::VectorXd>& estimateDps) {
    addDifferencing(describe("differencing", std::nullopt, estimateDps));
}

void FusionReportBuilder::addDifferencing(EstimateRow row) {
    addRow(std::move(row), std::nullopt);
}

void FusionReportBuilder::addAdaptive(const Eigen::Ref<const Eigen::VectorXd>& estimateDps) {
    addAdaptive(describe("adaptive", std::nullopt, estimateDps));
}

void FusionReportBuilder::addAdaptive(EstimateRow row) {
    addRow(std::move(row), std::nullopt);
    hasAdaptive_ = true;
}

FusionReport FusionReportBuilder::finish(const GyroArrayModel& array) const {
    FusionReport report = report_;
    for (const EstimateRow& row : individual_) {
        report.rows.push_back(row);
        report.bandwidthHz.push_back(std::nullopt);
        report.bandwidthConverged.push_back(true);
    }
    report.differencingIsPlainMean = differencingEqualsPlainMean(array);
    if (report.differencingIsPlainMean) {
        report.notes.push_back("all gyros have the same RRW, so the differencing model's output "
                               "is exactly the plain mean of the gyros (docs/model.md)");
    }
    if (!bandwidthsConverged_) {
        report.notes.push_back("some bandwidths are missing: the filter's gain did not converge "
                               "within the computation's sample budget");
    }
    if (!report.hasReference) {
        report.notes.push_back("no reference: error statistics are not available");
    }
    report.notes.push_back("bandwidth: half-power (-3.0103 dB) point of the converged discrete "
                           "filter for a rate common to all gyros; '> Nyquist' = |H| stays above "
                           "half power up to Nyquist (differencing: passes a common rate "
                           "unchanged), 'n/a' = not a filter (empty in CSV)");
    if (hasAdaptive_) {
        report.notes.push_back("adaptive: the direct model with q_omega following the motion "
                               "(docs/adaptive-model.md); bandwidth 'n/a': it is not a linear "
                               "filter");
    }
    return report;
}

FusionReport fusionReport(const Recording& recording, const FusionReportSpec& spec) {
    recording.validate();
    if (recording.gyroCount() != spec.array.gyroCount()) {
        throw std::invalid_argument("the recording has " + std::to_string(recording.gyroCount()) +
                                    " gyro channels, the array model " +
                                    std::to_string(spec.array.gyroCount()));
    }
    FusionReportBuilder builder(recording, spec.reference, spec.span);
    for (const double q : spec.qOmegas) {
        DirectFilter direct(spec.array, q, spec.options);
        builder.addDirect(q, runFilter(direct, recording),
                          directBandwidth(spec.array, q, spec.options));
    }
    DifferencingFilter differencing(spec.array, spec.options);
    builder.addDifferencing(runFilter(differencing, recording));
    return builder.finish(spec.array);
}

Table fusionTable(const FusionReport& report, const std::string& title,
                  const std::vector<std::string>& provenance) {
    const bool sine = !report.rows.empty() && report.rows.front().sine.has_value();
    std::vector<Table::Column> columns = {{"model"}, {"q_omega [deg/h]", 3}, {"mean [deg/s]", 6}};
    if (sine) {
        columns.push_back({"sine amplitude [deg/s]", 6});
        columns.push_back({"sine phase [deg]", 4});
    }
    if (report.hasReference) {
        columns.push_back({"mean error [deg/s]", 4});
        columns.push_back({"1-sigma error [deg/s]", 4});
        columns.push_back({"RMS error [deg/s]", 4});
        columns.push_back({"reduction vs gyro", 4});
        columns.push_back({"reduction vs mean", 4});
    }
    columns.push_back({"bandwidth [Hz]", 4});

    Table table(title, columns);
    for (const std::string& line : provenance) {
        table.addComment(line);
    }
    for (const std::string& note : report.notes) {
        table.addComment("note: " + note);
    }
    for (std::size_t i = 0; i < report.rows.size(); ++i) {
        const EstimateRow& row = report.rows[i];
        std::vector<Table::Cell> cells = {row.label, optionalCell(row.qOmega), row.meanDps};
        if (sine) {
            cells.emplace_back(row.sine ? row.sine->amplitudeDps : kNoValue);
            cells.emplace_back(row.sine ? row.sine->phaseRad * 180.0 / std::numbers::pi : kNoValue);
        }
        if (report.hasReference) {
            cells.emplace_back(row.error ? row.error->meanErrorDps : kNoValue);
            cells.emplace_back(row.error ? row.error->errorStdDps : kNoValue);
            cells.emplace_back(row.error ? row.error->rmsErrorDps : kNoValue);
            cells.push_back(optionalCell(row.reductionVsIndividual));
            cells.push_back(optionalCell(row.reductionVsMean));
        }
        cells.push_back(
            bandwidthCell(row, report.bandwidthHz[i],
                          i >= report.bandwidthConverged.size() || report.bandwidthConverged[i]));
        table.addRow(std::move(cells));
    }
    return table;
}

} // namespace vgyro
