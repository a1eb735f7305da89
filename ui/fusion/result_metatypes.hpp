#pragma once
// The pipeline's result types as Qt meta-types, so they travel through queued signals.

#include "core/pipeline/fusion_result.hpp"
#include "core/pipeline/live_computation.hpp"

#include <QMetaType>

Q_DECLARE_METATYPE(vgyro::FusionResultPtr)
Q_DECLARE_METATYPE(vgyro::LiveShape)

namespace vgyro::ui {

// Registers them for queued connections; cheap to call more than once.
inline void registerResultMetatypes() {
    qRegisterMetaType<vgyro::FusionResultPtr>();
    qRegisterMetaType<vgyro::LiveShape>();
}

} // namespace vgyro::ui
