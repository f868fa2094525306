#pragma once
/// \file
/// The flight envelope the simulators are built for: the ranges the configuration's flight
/// condition (core/config/config.cpp) and a scenario's tanker (core/sim/scenario.cpp) are both
/// checked against, declared once.

namespace aar {

/// Lowest true airspeed [m/s].
inline constexpr double kMinAirspeed_mps = 20.0;
/// Highest true airspeed [m/s].
inline constexpr double kMaxAirspeed_mps = 340.0;
/// Lowest pressure altitude [m].
inline constexpr double kMinAltitude_m = -500.0;
/// Highest pressure altitude [m].
inline constexpr double kMaxAltitude_m = 20000.0;

}  // namespace aar
