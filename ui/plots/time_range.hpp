#pragma once
// A span of the time axis, a value of its own so that sessions need no plot header.

namespace vgyro::ui {

// A closed time interval t0S..t1S [s].
struct TimeRange {
    double t0S = 0.0;
    double t1S = 0.0;
};

} // namespace vgyro::ui
