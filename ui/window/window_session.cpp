#include "ui/window/window_session.hpp"

#include "ui/controllers/live_controller.hpp"
#include "ui/live/live_source_panel.hpp"
#include "ui/panels/array_model_panel.hpp"
#include "ui/panels/filter_panel.hpp"
#include "ui/panels/reference_panel.hpp"
#include "ui/plots/time_plot.hpp"
#include "ui/views/time_series_view.hpp"

#include <utility>

namespace vgyro::ui {

Session gatherSession(const WindowSessionParts& parts, std::optional<SourceOrigin> origin,
                      bool zoomed) {
    Session s;
    s.origin = std::move(origin);
    s.array = parts.array->parameters();
    s.qOmega = parts.filter->qOmega();
    const AdaptiveModelBox& adaptive = *parts.filter->adaptiveModel();
    s.adaptive = AdaptiveSession{adaptive.enabled(), adaptive.options()};
    s.referenceMode = parts.reference->mode();
    s.referenceValues = parts.reference->values();
    if (zoomed) {
        s.view = parts.timeView->rawPlot()->visibleTimeRange();
    }
    s.comparedGyro = parts.timeView->comparedGyro();
    s.live = LiveSession{parts.livePanel->fields(), parts.live->windowS()};
    return s;
}

void applyLiveSettings(const WindowSessionParts& parts, const Session& session) {
    if (session.live) {
        parts.livePanel->setFields(session.live->fields);
        parts.live->setWindowS(session.live->windowS);
    }
}

void applyLiveOnlySession(const WindowSessionParts& parts, const Session& session) {
    parts.filter->setQOmega(session.qOmega);
    if (session.adaptive) {
        parts.filter->adaptiveModel()->setChoice(session.adaptive->enabled,
                                                 session.adaptive->options);
    }
    parts.reference->setValues(session.referenceValues);
    parts.reference->setMode(session.referenceMode);
    parts.array->setFilterOptions(session.array.options);
    parts.live->setPendingArray(session.array);
}

} // namespace vgyro::ui
