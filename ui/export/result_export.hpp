#pragma once
// Files made from a fusion result: the statistics table and the fused time series as CSV,
// each with the parameters and the data's provenance in its header. Every file goes through
// a temporary file and a rename, so a failed export leaves no half-written file.

#include "core/io/table.hpp"
#include "ui/fusion/fusion_request.hpp"

#include <string>
#include <vector>

namespace vgyro::ui {

// "source: ...", the array's noise, the filter options, q_omega and the reference: what it
// takes to reproduce the numbers.
std::vector<std::string> resultProvenance(const FusionResult& result, const std::string& source);

// The statistics table of the result (rows like the paper's Tables 2-5).
Table statisticsTable(const FusionResult& result, const std::string& source);

// Throws std::runtime_error naming the file when it cannot be written.
void writeTableCsv(const std::string& path, const Table& table);
void writeTableMarkdown(const std::string& path, const Table& table);
// time_s, reference_dps (when there is one), direct_dps, differencing_dps, then the errors
// of both against the reference; only the samples of `span` when given.
void writeFusedCsv(const std::string& path, const FusionResult& result, const std::string& source,
                   const std::optional<SampleSpan>& span = std::nullopt);

} // namespace vgyro::ui
