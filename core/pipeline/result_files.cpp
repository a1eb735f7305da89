#include "core/pipeline/result_files.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/text_format.hpp"
#include "core/pipeline/provenance.hpp"

#include <array>
#include <charconv>
#include <ctime>
#include <stdexcept>

namespace vgyro {

namespace {

void writeAtomically(const std::string& path, const auto& write) {
    AtomicFileWriter file(path);
    write(file.stream());
    file.commit();
}

// The report of results that differ in q_omega only: their own report for one result, else
// one assembled from every direct estimate.
FusionReport combinedReport(const std::vector<FusionResultPtr>& results) {
    if (results.size() == 1) {
        return results.front()->report;
    }
    const FusionResult& first = *results.front();
    FusionReportBuilder builder(*first.request.recording, first.resolvedReference,
                                first.request.statisticsSpan);
    for (const FusionResultPtr& result : results) {
        builder.addDirect(result->request.qOmega, *result->directDps, result->bandwidth);
    }
    builder.addDifferencing(*first.differencingDps);
    if (first.adaptiveDps) {
        builder.addAdaptive(*first.adaptiveDps);
    }
    return builder.finish(*first.request.array);
}

std::string writtenAt() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    std::array<char, 32> text{};
    return {text.data(), std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc)};
}

// Float32 values as the doubles their shortest decimal texts read back as, so that the file
// shows a float's own digits ("1234.5677"), not its binary expansion ("1234.5677490234375").
Eigen::VectorXd shortestDecimals(const Eigen::Ref<const Eigen::VectorXf>& values) {
    Eigen::VectorXd decimals(values.size());
    std::array<char, 32> text{};
    for (Eigen::Index k = 0; k < values.size(); ++k) {
        const char* const end =
            std::to_chars(text.data(), text.data() + text.size(), values[k]).ptr;
        std::from_chars(text.data(), end, decimals[k]);
    }
    return decimals;
}

} // namespace

Table statisticsTable(const std::vector<FusionResultPtr>& results, const std::string& source) {
    return fusionTable(combinedReport(results), "Fusion statistics",
                       resultProvenance(results, source));
}

void writeTableCsv(const std::string& path, const Table& table) {
    writeAtomically(path, [&](std::ostream& out) { table.writeCsv(out); });
}

void writeTableMarkdown(const std::string& path, const Table& table) {
    writeAtomically(path, [&](std::ostream& out) { table.writeMarkdown(out); });
}

void writeFusedCsv(const std::string& path, const std::vector<FusionResultPtr>& results,
                   const std::string& source, const std::optional<SampleSpan>& span) {
    const std::vector<std::string> provenance = resultProvenance(results, source);
    const FusionResult& first = *results.front();
    const Recording& recording = *first.request.recording;
    const SampleSpan part = span.value_or(SampleSpan{0, recording.sampleCount()});
    if (part.first < 0 || part.count < 0 || part.first + part.count > recording.sampleCount()) {
        throw std::invalid_argument("fused series: the span lies outside the recording");
    }
    const auto segment = [&](const Eigen::VectorXd& v) {
        return Eigen::VectorXd(v.segment(part.first, part.count));
    };
    // The columns view these vectors; they live until the file is written.
    std::vector<std::pair<std::string, Eigen::VectorXd>> data;
    data.emplace_back("time_s", recording.timeS.segment(part.first, part.count).values());
    if (first.referenceDps) {
        data.emplace_back("reference_dps", segment(*first.referenceDps));
    }
    const auto directName = [&](const FusionResult& result, const std::string& suffix) {
        return results.size() == 1
                   ? "direct" + suffix
                   : "direct_q" + shortestNumberText(result.request.qOmega) + suffix;
    };
    for (const FusionResultPtr& result : results) {
        data.emplace_back(directName(*result, "_dps"), segment(*result->directDps));
    }
    data.emplace_back("differencing_dps", segment(*first.differencingDps));
    if (first.adaptiveDps) {
        data.emplace_back("adaptive_dps", segment(*first.adaptiveDps));
        data.emplace_back(
            "adaptive_q_omega_deg_h",
            shortestDecimals(first.adaptiveQOmegaDegH->segment(part.first, part.count)));
    }
    data.emplace_back(
        "mean_of_gyros_dps",
        Eigen::VectorXd(
            recording.ratesDps.middleCols(part.first, part.count).colwise().mean().transpose()));
    if (first.referenceDps) {
        const auto error = [&](const Eigen::VectorXd& estimateDps) {
            return Eigen::VectorXd(estimateDps.segment(part.first, part.count) -
                                   first.referenceDps->segment(part.first, part.count));
        };
        for (const FusionResultPtr& result : results) {
            data.emplace_back(directName(*result, "_error_dps"), error(*result->directDps));
        }
        data.emplace_back("differencing_error_dps", error(*first.differencingDps));
        if (first.adaptiveDps) {
            data.emplace_back("adaptive_error_dps", error(*first.adaptiveDps));
        }
    }
    std::vector<CsvColumn> columns;
    for (const auto& [header, values] : data) {
        columns.emplace_back(header, values);
    }
    std::vector<std::string> comments = {"vgyro fused rates [deg/s], written " + writtenAt()};
    comments.insert(comments.end(), provenance.begin(), provenance.end());
    writeColumnsCsv(path, comments, columns);
}

} // namespace vgyro
