#pragma once
// What one run of the fusion models needs: the recording, the array model, the filter
// options, the reference, q_omega and whether the adaptive model runs, with a revision that says
// when the data changed.

#include "core/analysis/statistics.hpp"
#include "core/filters/adaptive_direct_filter.hpp"
#include "core/filters/filter_options.hpp"
#include "core/model/gyro_array.hpp"
#include "core/model/recording.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <variant>

namespace vgyro {

// How the true rate is known. FittedSine is resolved in the worker (the frequency search
// costs tens of milliseconds on long recordings).
struct ReferenceChoice {
    struct FittedSine {
        double minFrequencyHz = 0.0;
        double maxFrequencyHz = 0.0;
        bool operator==(const FittedSine&) const = default;
    };
    std::variant<ReferenceSignal, FittedSine> kind = ReferenceSignal::none();
    bool operator==(const ReferenceChoice&) const = default;
};

struct FusionRequest {
    std::shared_ptr<const Recording> recording;
    std::shared_ptr<const GyroArrayModel> array;
    FilterOptions options;
    ReferenceChoice reference;
    double qOmega = 1e4; // direct model's tuning parameter [paper unit, "deg/h"]
    // The adaptive direct model with these options; none: it does not run. Independent of
    // qOmega, so a q_omega move never re-runs it.
    std::optional<AdaptiveOptions> adaptive;
    // Statistics over this span only (the zoomed view); the filters always run over all.
    std::optional<SampleSpan> statisticsSpan;
    // Changes whenever recording, array or options change: the worker keeps the filter
    // outputs of the current revision and re-runs only what a new request invalidates.
    std::uint64_t dataRevision = 0;
};

} // namespace vgyro
