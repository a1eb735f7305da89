#include "core/pipeline/statistics_note.hpp"

#include <cstdio>
#include <utility>

namespace vgyro {

namespace {

std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", value);
    return text;
}

} // namespace

bool StatisticsNote::appliesTo(const FusionResult& result) const {
    return dataRevision == result.request.dataRevision && reference == result.resolvedReference &&
           span == result.request.statisticsSpan;
}

std::string criterionTitle(TuningCriterion criterion) {
    switch (criterion) {
    case TuningCriterion::ErrorStd:
        return "1-sigma error";
    case TuningCriterion::ErrorRms:
        return "RMS error";
    case TuningCriterion::LogLikelihood:
        break;
    }
    return "likelihood";
}

StatisticsNote bestQOmegaNote(const FusionResult& result, const QOmegaTuning& tuning) {
    std::string text = "best q_omega by " + criterionTitle(tuning.criterion) + ": " +
                       shortNumber(tuning.best.qOmegaDegH) + " deg/h (";
    text += criterionNeedsReference(tuning.criterion)
                ? shortNumber(tuning.best.value) + " deg/s)"
                : "log-likelihood " + shortNumber(tuning.best.value) + ")";
    if (tuning.bestAtRangeEnd) {
        text += ", at the end of the range searched: the optimum may lie beyond it";
    }
    return {result.request.dataRevision, result.resolvedReference, result.request.statisticsSpan,
            std::move(text)};
}

} // namespace vgyro
