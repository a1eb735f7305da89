#include "ui/source/loaded_source.hpp"

#include "core/io/csv_reader.hpp"
#include "core/io/mat_file.hpp"
#include "core/model/units.hpp"
#include "core/sim/scenarios.hpp"
#include "ui/source/file_layout.hpp"

#include <QFileInfo>

namespace vgyro::ui {

namespace {

NoiseParameters noiseOf(const GyroArrayModel& array) {
    NoiseParameters noise;
    for (const GyroNoise& gyro : array.gyros()) {
        noise.arwDegPerSqrtHour.push_back(units::arwToDegPerSqrtHour(gyro.arwDpsPerSqrtHz));
        noise.rrwDegPerHourPerSqrtHour.push_back(
            units::rrwToDegPerHourPerSqrtHour(gyro.rrwDpsPerSqrtS));
    }
    if (array.hasCorrelation()) {
        noise.arwCorrelation = array.arwCorrelation();
    }
    return noise;
}

LoadedSource fromCsv(const QString& path, LoadProgress* progress,
                     const std::optional<ColumnMapping>& mapping) {
    CsvReadOptions options = mapping ? csvReadOptions(*mapping) : CsvReadOptions{};
    if (progress) {
        options.progress = [progress](std::size_t done, std::size_t total) {
            progress->fraction =
                total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
            return !progress->cancel.load();
        };
    }
    CsvReadResult result = readCsvFile(path.toStdString(), options);
    LoadedSource source;
    const CsvReport& report = result.report;
    if (report.skippedLines > 0) {
        source.warnings << QStringLiteral("%1 bad lines skipped").arg(report.skippedLines);
    }
    if (report.timeGaps > 0) {
        source.warnings << QStringLiteral("%1 gaps in the time stamps (steps > 1.5 sample periods)")
                               .arg(report.timeGaps);
    }
    source.recording = std::make_shared<const Recording>(std::move(result.recording));
    return source;
}

// The outcome of a load that worked, with what the plots need of the new recording.
LoadOutcome loaded(LoadedSource source) {
    source.channelSummaries = summarizeRows(source.recording->timeS, source.recording->ratesDps);
    return {std::move(source), {}};
}

} // namespace

LoadOutcome loadRecordingFile(const QString& path, LoadProgress* progress,
                              const std::optional<ColumnMapping>& mapping) {
    try {
        LoadedSource source;
        if (isMatFile(path)) {
            source.recording = std::make_shared<const Recording>(
                readMatFile(path.toStdString(),
                                mapping ? matReadOptions(*mapping) : MatReadOptions{})
                    .recording);
        } else {
            source = fromCsv(path, progress, mapping);
            source.noise = noiseFromHeader(readHeaderParameters(path.toStdString()),
                                               source.recording->gyroCount());
        }
        source.origin = {SourceOrigin::Kind::File, path, mapping, {}, 0};
        source.title = QFileInfo(path).fileName();
        return loaded(std::move(source));
    } catch (const CsvCancelled&) {
        return {std::nullopt, QStringLiteral("loading %1 was cancelled").arg(path)};
    } catch (const std::exception& error) {
        return {std::nullopt, QString::fromStdString(error.what())};
    }
}

LoadOutcome simulateScenario(const QString& scenarioName, std::uint64_t seed) {
    try {
        const Scenario preset = scenario(scenarioName.toStdString(), seed);
        LoadedSource source;
        source.origin = {SourceOrigin::Kind::Simulation, {}, std::nullopt, scenarioName, seed};
        source.recording = std::make_shared<const Recording>(simulateArray(preset.spec));
        source.title = QStringLiteral("simulation %1 (seed %2)").arg(scenarioName).arg(seed);
        source.noise = noiseOf(preset.spec.array);
        return loaded(std::move(source));
    } catch (const std::exception& error) {
        return {std::nullopt, QString::fromStdString(error.what())};
    }
}

LoadOutcome loadOrigin(const SourceOrigin& origin, LoadProgress* progress) {
    return origin.kind == SourceOrigin::Kind::File
               ? loadRecordingFile(origin.filePath, progress, origin.mapping)
               : simulateScenario(origin.scenarioName, origin.seed);
}

} // namespace vgyro::ui
