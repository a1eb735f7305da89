#include "core/pipeline/sweep.hpp"

#include "core/filters/differencing_filter.hpp"
#include "core/filters/direct_filter.hpp"
#include "core/pipeline/provenance.hpp"

namespace vgyro {

Table sweepTable(const FusionRequest& request, const std::vector<double>& qOmegas,
                 const std::string& source, const FusionComputation::Superseded& cancelled,
                 const std::function<void()>& modelDone) {
    const Recording& recording = *request.recording;
    const ReferenceSignal reference = resolveReference(request.reference, recording);
    FusionReportBuilder builder(recording, reference, request.statisticsSpan);
    for (const double q : qOmegas) {
        DirectFilter direct(*request.array, q, request.options);
        builder.addDirect(q, runFilterInBlocks(direct, recording, cancelled),
                          directBandwidth(*request.array, q, request.options));
        modelDone();
    }
    DifferencingFilter differencing(*request.array, request.options);
    builder.addDifferencing(runFilterInBlocks(differencing, recording, cancelled));
    modelDone();
    if (request.adaptive) {
        AdaptiveDirectFilter adaptive(*request.array, *request.adaptive, request.options);
        builder.addAdaptive(runFilterInBlocks(adaptive, recording, cancelled));
        modelDone();
    }
    return fusionTable(builder.finish(*request.array), "q_omega sweep",
                       runProvenance(request, reference, qOmegas, source));
}

} // namespace vgyro
