#pragma once
// What the live panel's fields hold, as plain values: a session stores them without the
// widget, and the panel checks them when Connect builds a source.

#include "ui/live/serial_settings.hpp"

#include <QString>

namespace vgyro::ui {

enum class LiveMode { Serial, Replay };

// The ranges of the nominal rate [Hz] and replay speed fields.
inline constexpr double kLiveMaxNominalFsHz = 1.0e6;
inline constexpr double kLiveMaxReplaySpeed = 1000.0;

// Every field, sensible or not.
struct LiveFields {
    LiveMode mode = LiveMode::Serial;
    // Port, baud rate (0 when the field holds no number), framing, nominal rate (also the
    // replay's), reconnect and the record folder field; its frameFormat is not used.
    SerialSettings serial;
    bool record = false;
    QString frameFormatSpec;
    QString replayFile;
    double replaySpeed = 1.0;
    bool operator==(const LiveFields&) const = default;
};

} // namespace vgyro::ui
