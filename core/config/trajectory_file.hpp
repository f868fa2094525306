#pragma once
/// \file
/// Tanker trajectory files (a scenario's `tanker.trajectory_file`; format in
/// docs/scenario_format.md): CSV with a header naming the columns and their units,
///   time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg
/// one row per sample: time [s], the reference point in W (north, east, down) [m], the Euler
/// attitude (roll, pitch, yaw: R_WT = R_z(yaw) R_y(pitch) R_x(roll)) [deg]. Blank lines and lines
/// starting with '#' are skipped. Reading, validating and fitting the spline of
/// core/sim/tanker_trajectory.hpp; writing rows in the same format. Not real-time safe (throws
/// InputError "file:line: column: problem").

#include <cstddef>
#include <iosfwd>
#include <string>

#include "core/sim/tanker_trajectory.hpp"

namespace aar {

/// Largest trajectory file: 64 MiB, 2^19 rows of 128 bytes (seven numbers at full precision)
/// [bytes].
inline constexpr std::size_t kMaxTrajectoryFileBytes = std::size_t{64} << 20;
/// Most rows of a trajectory: 2^19, 87 minutes at 100 Hz (13 doubles a row in memory, 55 MB) [-].
inline constexpr std::size_t kMaxTrajectoryRows = std::size_t{1} << 19;
/// Largest |pitch| of a row [deg]: the Euler angles are singular at 90 deg; a tanker's pitch
/// stays far inside.
inline constexpr double kMaxTrajectoryPitch_deg = 60.0;
/// Largest load factor |a - g| / g at a row (the spline's acceleration is linear between rows, so
/// its largest value is at a row): a transport's limit manoeuvring load factor, 2.5 (CS 25.337)
/// [-].
inline constexpr double kMaxTrajectoryLoadFactor = 2.5;
/// Least and largest angle of attack of the velocity through still air at a row [deg]: the node's
/// plausibility limits of an aircraft state (flight.angle_of_attack_deg's range), so that a
/// player flying the table to a node is not refused.
inline constexpr double kMinTrajectoryAlpha_deg = -10.0;
/// As kMinTrajectoryAlpha_deg, the largest [deg].
inline constexpr double kMaxTrajectoryAlpha_deg = 20.0;
/// Largest |sideslip| at a row [deg] (the node's limit, flight.sideslip_deg's range).
inline constexpr double kMaxTrajectorySideslip_deg = 30.0;
/// Largest |angular rate| at a row [rad/s] (the node's limit on w_WB_B).
inline constexpr double kMaxTrajectoryRate_radps = 6.0;
/// The header line of a trajectory file.
inline constexpr const char* kTrajectoryHeader =
    "time_s,north_m,east_m,down_m,roll_deg,pitch_deg,yaw_deg";

/// Parses and validates trajectory text (`origin` names it in messages) and fits its spline:
/// the header, seven finite numbers a row, times strictly increasing (shifted so that the first
/// row is t = 0), north and east in [-1e6, 1e6] m, down in [-20000, 500] m, roll in [-180, 180],
/// pitch in [-60, 60] and yaw in [-360, 360] deg, at least kMinTrajectoryRows and at most
/// kMaxTrajectoryRows rows, and at every row the spline's speed in [20, 340] m/s (the flight
/// envelope; still air, so the airspeed), its load factor at most kMaxTrajectoryLoadFactor, the
/// angle of attack and sideslip of the velocity in T and the angular rate within the node's
/// limits (kMinTrajectoryAlpha_deg ... kMaxTrajectoryRate_radps).
/// Throws InputError.
TankerTrajectory ParseTrajectory(const std::string& text, const std::string& origin);

/// Loads a trajectory file: a regular file of at most kMaxTrajectoryFileBytes
/// (core/config/input_file.hpp), then as ParseTrajectory. Throws InputError.
TankerTrajectory LoadTrajectory(const std::string& path);

/// Writes the header line (with a newline) of the format.
void WriteTrajectoryHeader(std::ostream& out);

/// Writes one row: time [s], position in W [m], attitude `q_WT` as roll, pitch, yaw [deg], at
/// full precision.
void WriteTrajectoryRow(std::ostream& out, double t_s, const Vec3& p_W, const Quat& q_WT);

}  // namespace aar
