#include "analysis/fusion_report.hpp"

#include "analysis/frequency_response.hpp"
#include "filters/differencing_filter.hpp"
#include "filters/direct_filter.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vgyro {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

io::Table::Cell optionalCell(const std::optional<double>& value) {
    return value ? io::Table::Cell(*value) : io::Table::Cell(kNoValue);
}

} // namespace

Eigen::VectorXd runFilter(FusionFilter& filter, const Recording& recording) {
    Eigen::VectorXd estimate(recording.sampleCount());
    filter.process(recording.ratesDps, estimate);
    return estimate;
}

namespace {

// The discrete bandwidth, or nothing when the covariance recursion does not converge in
// the sample budget: a missing figure must not cost the user the whole table.
std::optional<double> directBandwidthHz(const GyroArrayModel& array, double qOmega,
                                        const FilterOptions& options, bool& converged) {
    try {
        return bandwidthHz(discreteDirectResponse(array, qOmega, options));
    } catch (const std::runtime_error&) {
        converged = false;
        return std::nullopt;
    }
}

} // namespace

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

FusionReport fusionReport(const Recording& recording, const FusionReportSpec& spec) {
    recording.validate();
    if (recording.gyroCount() != spec.array.gyroCount()) {
        throw std::invalid_argument("the recording has " + std::to_string(recording.gyroCount()) +
                                    " gyro channels, the array model " +
                                    std::to_string(spec.array.gyroCount()));
    }
    const SampleSpan span = spec.span.value_or(SampleSpan{0, recording.sampleCount()});
    const Recording part = slice(recording, span);
    const std::optional<Eigen::VectorXd> reference = referenceValues(spec.reference, part);

    FusionReport report;
    report.hasReference = reference.has_value();
    std::vector<EstimateRow> individual = individualGyroRows(part, reference, spec.reference);
    const NoiseBaseline baseline = noiseBaseline(individual);
    const auto addRow = [&](std::string label, std::optional<double> q,
                            const Eigen::VectorXd& estimate, std::optional<double> bandwidth) {
        report.rows.push_back(describeEstimate(std::move(label), q,
                                               estimate.segment(span.first, span.count), part.timeS,
                                               reference, spec.reference, baseline));
        report.bandwidthHz.push_back(bandwidth);
    };

    bool bandwidthsConverged = true;
    for (const double q : spec.qOmegas) {
        DirectFilter direct(spec.array, q, spec.options);
        addRow("direct", q, runFilter(direct, recording),
               directBandwidthHz(spec.array, q, spec.options, bandwidthsConverged));
    }
    DifferencingFilter differencing(spec.array, spec.options);
    addRow("differencing", std::nullopt, runFilter(differencing, recording), std::nullopt);
    for (EstimateRow& row : individual) {
        report.rows.push_back(std::move(row));
        report.bandwidthHz.push_back(std::nullopt);
    }

    report.differencingIsPlainMean = differencingEqualsPlainMean(spec.array);
    if (report.differencingIsPlainMean) {
        report.notes.push_back("all gyros have the same RRW, so the differencing model's output "
                               "is exactly the plain mean of the gyros (MODEL.md)");
    }
    if (!bandwidthsConverged) {
        report.notes.push_back("some bandwidths are missing: the filter's gain did not converge "
                               "within the computation's sample budget");
    }
    if (!report.hasReference) {
        report.notes.push_back("no reference: error statistics are not available");
    }
    report.notes.push_back("bandwidth: -3 dB of the converged discrete filter for a rate common "
                           "to all gyros; '-' = not below Nyquist (differencing: all-pass)");
    return report;
}

io::Table fusionTable(const FusionReport& report, const std::string& title,
                      const std::vector<std::string>& provenance) {
    const bool sine = !report.rows.empty() && report.rows.front().sine.has_value();
    std::vector<io::Table::Column> columns = {
        {"model"}, {"q_omega [deg/h]", 3}, {"mean [deg/s]", 6}};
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

    io::Table table(title, columns);
    for (const std::string& line : provenance) {
        table.addComment(line);
    }
    for (const std::string& note : report.notes) {
        table.addComment("note: " + note);
    }
    for (std::size_t i = 0; i < report.rows.size(); ++i) {
        const EstimateRow& row = report.rows[i];
        std::vector<io::Table::Cell> cells = {row.label, optionalCell(row.qOmega), row.meanDps};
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
        cells.push_back(optionalCell(report.bandwidthHz[i]));
        table.addRow(std::move(cells));
    }
    return table;
}

} // namespace vgyro
