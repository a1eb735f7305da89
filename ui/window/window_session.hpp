#pragma once
// The main window's session: what its panels, time view and live controller hold, gathered
// into a Session, and the part of a session that needs no data given back to them.

#include "ui/session/session.hpp"

#include <optional>

namespace vgyro::ui {

class ArrayModelPanel;
class FilterPanel;
class LiveController;
class LiveSourcePanel;
class ReferencePanel;
class TimeSeriesView;

struct WindowSessionParts {
    ArrayModelPanel* array;
    FilterPanel* filter;
    ReferencePanel* reference;
    LiveSourcePanel* livePanel;
    LiveController* live;
    TimeSeriesView* timeView;
};

// origin: the recording's, none while streaming or without data (a live-only session);
// zoomed: whether the view is kept (a zoomed span of the recording).
Session gatherSession(const WindowSessionParts& parts, std::optional<SourceOrigin> origin,
                      bool zoomed);

// The live settings (the port's fields, the plot window) when the session has them.
void applyLiveSettings(const WindowSessionParts& parts, const Session& session);

// A live-only session: what needs no data now; the per-gyro noise waits for the stream's
// gyro count.
void applyLiveOnlySession(const WindowSessionParts& parts, const Session& session);

} // namespace vgyro::ui
