#pragma once
// A recording brought in from a file or the simulator, with what the GUI shows about it.
// Loading runs off the GUI thread; errors come back as text, and a failed load leaves the
// previous source in place.

#include "core/io/noise_header.hpp"
#include "core/model/recording.hpp"
#include "core/pipeline/series_summary.hpp"
#include "ui/source/column_mapping.hpp"

#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

namespace vgyro::ui {

// Where a recording came from, enough to bring it in again (recent files, session files).
struct SourceOrigin {
    enum class Kind { File, Simulation };
    Kind kind = Kind::File;
    QString filePath; // Kind::File
    // Kind::File: how its columns are read; nullopt: as the readers detect them.
    std::optional<ColumnMapping> mapping;
    QString scenarioName;   // Kind::Simulation: a core/sim preset
    std::uint64_t seed = 0; // Kind::Simulation
};

struct LoadedSource {
    SourceOrigin origin;
    std::shared_ptr<const Recording> recording;
    // One per gyro, for the raw plots; made by the loading thread.
    std::vector<SeriesSummaryPtr> channelSummaries;
    QString title; // file name or "simulation <preset> (seed N)"
    // The array's noise as the file's header or the simulation states it.
    std::optional<NoiseParameters> noise;
    QStringList warnings; // skipped lines, time-stamp gaps
};

struct LoadOutcome {
    std::optional<LoadedSource> source;
    QString error; // when source is empty: the reader's message (file:line:column: ...)
};

// Progress of a running load in 0..1, and a flag to cancel it, shared with the GUI.
struct LoadProgress {
    std::atomic<double> fraction{0.0};
    std::atomic<bool> cancel{false};
};

// A CSV/TSV/text file, or a .mat file by its extension, read with the mapping's options
// (a mapping of the other format is an error). Never throws.
LoadOutcome loadRecordingFile(const QString& path, LoadProgress* progress = nullptr,
                              const std::optional<ColumnMapping>& mapping = std::nullopt);
// A preset of core/sim/scenarios. Never throws.
LoadOutcome simulateScenario(const QString& scenarioName, std::uint64_t seed);
LoadOutcome loadOrigin(const SourceOrigin& origin, LoadProgress* progress = nullptr);

} // namespace vgyro::ui
