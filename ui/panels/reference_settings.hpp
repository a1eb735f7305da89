#pragma once
// The reference panel's choice as plain values, with the names a session file gives the
// modes (no widget needed to read or write them).

#include <QString>

namespace vgyro::ui {

enum class ReferenceMode { Column, None, Constant, Sine, FittedSine };

// Fields of a mode for a session file: constant [deg/s]; sine amplitude [deg/s],
// frequency [Hz], phase [deg], offset [deg/s]; fit range [Hz].
struct ReferenceValues {
    double constantDps = 0.0;
    double amplitudeDps = 100.0;
    double frequencyHz = 0.5;
    double phaseDeg = 0.0;
    double offsetDps = 0.0;
    double fitMinHz = 0.01;
    double fitMaxHz = 10.0;
};

// "column", "none", "constant", "sine", "fitted-sine".
QString referenceModeName(ReferenceMode mode);
// Throws std::invalid_argument for an unknown name.
ReferenceMode referenceModeFromName(const QString& name);

} // namespace vgyro::ui
