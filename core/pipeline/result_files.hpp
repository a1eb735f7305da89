#pragma once
// Files made from fusion results: the statistics table and the fused time series as CSV, each
// with the run's provenance in its header. The GUI's exports and vgyro-cli write them with
// these same functions, so the same input and options give the same bytes. Every file goes
// through a temporary file and a rename, so a failed write leaves no half-written file.

#include "core/io/table.hpp"
#include "core/pipeline/fusion_result.hpp"

#include <optional>
#include <string>
#include <vector>

namespace vgyro {

// The statistics table of results that differ in q_omega only (see resultProvenance): one
// direct row per result, the differencing model, the adaptive model when it ran, every gyro, their
// average and the plain mean, like the paper's Tables 2-5.
Table statisticsTable(const std::vector<FusionResultPtr>& results, const std::string& source);

// Throw std::runtime_error naming the file when it cannot be written.
void writeTableCsv(const std::string& path, const Table& table);
void writeTableMarkdown(const std::string& path, const Table& table);

// The fused series of results that differ in q_omega only: time_s, reference_dps (when there
// is one), the direct estimate (direct_dps, or direct_q<q>_dps for each of several q_omega),
// differencing_dps, adaptive_dps and adaptive_q_omega_deg_h (when the adaptive model ran),
// mean_of_gyros_dps, then the errors of each estimate against the reference; only the samples of
// `span` when given. The first comment line says when the file was written (UTC); the rest is the
// provenance.
void writeFusedCsv(const std::string& path, const std::vector<FusionResultPtr>& results,
                   const std::string& source, const std::optional<SampleSpan>& span = std::nullopt);

} // namespace vgyro
