#pragma once
// Unit conversions between data-sheet units and the core's internal units (deg, s).
// Everything inside the core is in degrees and seconds; convert once at the boundary.

#include <numbers>

namespace vgyro::units {

inline constexpr double kSecondsPerHour = 3600.0;
// Angular frequency from frequency: omega [rad/s] = kRadPerCycle * f [Hz].
inline constexpr double kRadPerCycle = 2.0 * std::numbers::pi;

// ARW: deg/sqrt(h) -> (deg/s)/sqrt(Hz). 1 deg/sqrt(h) = (1/60) (deg/s)/sqrt(Hz).
constexpr double arwToDpsPerSqrtHz(double arwDegPerSqrtHour) {
    return arwDegPerSqrtHour / 60.0;
}
constexpr double arwToDegPerSqrtHour(double arwDpsPerSqrtHz) {
    return arwDpsPerSqrtHz * 60.0;
}

// RRW: deg/h/sqrt(h) -> (deg/s)/sqrt(s). 1 deg/h/sqrt(h) = 1/(3600*60) (deg/s)/sqrt(s).
constexpr double rrwToDpsPerSqrtS(double rrwDegPerHourPerSqrtHour) {
    return rrwDegPerHourPerSqrtHour / 216000.0;
}
constexpr double rrwToDegPerHourPerSqrtHour(double rrwDpsPerSqrtS) {
    return rrwDpsPerSqrtS * 216000.0;
}

// The paper's q_omega (quoted in "deg/h") is the amplitude density of the rate random
// walk: sigma_omega [(deg/s)/sqrt(s)] = q_omega / 3600 (docs/model.md, checked against Table 2).
constexpr double qOmegaToSigmaOmegaDpsPerSqrtS(double qOmegaPaper) {
    return qOmegaPaper / 3600.0;
}

// Bias instability: deg/s -> deg/h.
constexpr double dpsToDegPerHour(double dps) {
    return dps * kSecondsPerHour;
}
constexpr double degPerHourToDps(double degPerHour) {
    return degPerHour / kSecondsPerHour;
}

} // namespace vgyro::units
