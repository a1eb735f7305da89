#include "ui/export/result_export.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/noise_header.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace vgyro::ui {

namespace {

std::string number(double value) {
    std::ostringstream text;
    text.precision(10);
    text << value;
    return text.str();
}

std::string describe(const ReferenceSignal& reference) {
    return std::visit(
        [](const auto& kind) -> std::string {
            using Kind = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<Kind, ReferenceSignal::None>) {
                return "none";
            } else if constexpr (std::is_same_v<Kind, ReferenceSignal::Constant>) {
                return "constant " + number(kind.valueDps) + " deg/s";
            } else if constexpr (std::is_same_v<Kind, ReferenceSignal::Sine>) {
                return "sine " + number(kind.amplitudeDps) + " deg/s at " +
                       number(kind.frequencyHz) + " Hz, phase " +
                       number(kind.phaseRad * 180.0 / std::numbers::pi) + " deg, offset " +
                       number(kind.offsetDps) + " deg/s";
            } else {
                return "the recording's reference column";
            }
        },
        reference.kind);
}

void writeAtomically(const std::string& path, const auto& write) {
    AtomicFileWriter file(path);
    write(file.stream());
    file.commit();
}

} // namespace

std::vector<std::string> resultProvenance(const FusionResult& result, const std::string& source) {
    const FusionRequest& request = result.request;
    const Recording& recording = *request.recording;
    std::vector<std::string> lines = {"source: " + source + " (" +
                                          std::to_string(recording.gyroCount()) + " gyros, " +
                                          std::to_string(recording.sampleCount()) + " samples at " +
                                          number(recording.fsHz) + " Hz)",
                                      "provenance: " + recording.provenance};
    for (const std::string& line : noiseHeaderLines(*request.array)) {
        lines.push_back(line);
    }
    const FilterOptions& options = request.options;
    lines.push_back(std::string("initial_state=") +
                    (options.initialState == InitialStateMode::Zero ? "zero" : "first") +
                    " p0_bias_dps2=" + number(options.initialBiasVarianceDps2) +
                    " p0_rate_dps2=" + number(options.initialRateVarianceDps2));
    lines.push_back("q_omega_deg_per_h=" + number(request.qOmega));
    lines.push_back("reference: " + describe(result.resolvedReference));
    if (request.statisticsSpan) {
        const SampleSpan& span = *request.statisticsSpan;
        lines.push_back("statistics over t = " + number(recording.timeS(span.first)) + " .. " +
                        number(recording.timeS(span.first + span.count - 1)) + " s (" +
                        std::to_string(span.count) + " samples)");
    } else {
        lines.push_back("statistics over the whole recording");
    }
    return lines;
}

Table statisticsTable(const FusionResult& result, const std::string& source) {
    return fusionTable(result.report, "Fusion statistics", resultProvenance(result, source));
}

void writeTableCsv(const std::string& path, const Table& table) {
    writeAtomically(path, [&](std::ostream& out) { table.writeCsv(out); });
}

void writeTableMarkdown(const std::string& path, const Table& table) {
    writeAtomically(path, [&](std::ostream& out) { table.writeMarkdown(out); });
}

void writeFusedCsv(const std::string& path, const FusionResult& result, const std::string& source,
                   const std::optional<SampleSpan>& span) {
    const Recording& recording = *result.request.recording;
    const SampleSpan part = span.value_or(SampleSpan{0, recording.sampleCount()});
    const auto segment = [&](const Eigen::VectorXd& v) {
        return Eigen::VectorXd(v.segment(part.first, part.count));
    };
    // The columns view these vectors; they live until the file is written.
    std::vector<Eigen::VectorXd> data = {segment(recording.timeS)};
    std::vector<std::string> headers = {"time_s"};
    if (result.referenceDps) {
        data.push_back(segment(*result.referenceDps));
        headers.push_back("reference_dps");
    }
    data.push_back(segment(*result.directDps));
    headers.push_back("direct_dps");
    data.push_back(segment(*result.differencingDps));
    headers.push_back("differencing_dps");
    if (result.referenceDps) {
        data.push_back(segment(*result.directErrorDps));
        headers.push_back("direct_error_dps");
        data.push_back(segment(*result.differencingErrorDps));
        headers.push_back("differencing_error_dps");
    }
    std::vector<CsvColumn> columns;
    for (std::size_t i = 0; i < data.size(); ++i) {
        columns.emplace_back(headers[i], data[i]);
    }
    std::vector<std::string> comments = resultProvenance(result, source);
    comments.insert(comments.begin(), "vgyro fused rates [deg/s]");
    writeColumnsCsv(path, comments, columns);
}

} // namespace vgyro::ui
