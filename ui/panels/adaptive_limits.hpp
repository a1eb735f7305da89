#pragma once
// The ranges of the adaptive model's editors, which a session's values must respect too.

namespace vgyro::ui::adaptive_limits {

inline constexpr double kMinBankQOmega = 1e-3; // [deg/h]
inline constexpr double kMaxBankQOmega = 1e12; // [deg/h]
inline constexpr int kMaxModelsPerDecade = 100;

} // namespace vgyro::ui::adaptive_limits
