#pragma once
// A session file (JSON): the source (none for a live-only session), the array model, q_omega, the
// adaptive model's switch and options, the reference, the view and the live settings, so that
// reopening it gives the same picture. Paths are stored absolute and relative to the session file,
// and the relative one is tried when the absolute one is gone.

// Plain values only (no widget, no plot): the reader links Qt Core alone (fuzz/).
#include "core/filters/adaptive_direct_filter.hpp"
#include "ui/json/json_field_error.hpp"
#include "ui/live/live_fields.hpp"
#include "ui/panels/array_parameters.hpp"
#include "ui/panels/reference_settings.hpp"
#include "ui/plots/time_range.hpp"
#include "ui/source/loaded_source.hpp"

#include <QByteArray>
#include <QString>
#include <optional>

namespace vgyro::ui {

// The live panel's fields and the live plots' time window.
struct LiveSession {
    LiveFields fields;
    double windowS = 10.0;
    bool operator==(const LiveSession&) const = default;
};

// The filter panel's adaptive model: on or off, and its options either way.
struct AdaptiveSession {
    bool enabled = true;
    AdaptiveOptions options;
    bool operator==(const AdaptiveSession&) const = default;
};

struct Session {
    // The recording; none in a live-only session (only the live settings and the model).
    std::optional<SourceOrigin> origin;
    ArrayParameters array;
    double qOmega = 1e4;
    std::optional<AdaptiveSession> adaptive; // none in sessions written before the model
    ReferenceMode referenceMode = ReferenceMode::Column;
    ReferenceValues referenceValues;
    std::optional<TimeRange> view; // the zoomed time range, none for the whole recording
    int comparedGyro = 0;
    std::optional<LiveSession> live; // none in sessions written before live mode
};

inline constexpr int kSessionFormatVersion = 1;

// sessionDirectory: where relative paths are taken from.
QByteArray sessionToJson(const Session& session, const QString& sessionDirectory);
// Throws JsonFieldError naming fileName and what is wrong.
Session sessionFromJson(const QByteArray& json, const QString& fileName,
                        const QString& sessionDirectory);

// Through QSaveFile; throws JsonFieldError when the file cannot be written or read.
void writeSessionFile(const QString& path, const Session& session);
Session readSessionFile(const QString& path);

} // namespace vgyro::ui
