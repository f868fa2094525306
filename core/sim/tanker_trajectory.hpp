#pragma once
/// \file
/// A tanker trajectory given as a time series (a host's or a flight test's recording: position in
/// W and Euler attitude at given times), interpolated so that the hose exit's position, velocity
/// and acceleration and the tanker's angular rate are continuous: each of the six channels
/// (north, east, down [m]; roll phi, pitch theta, yaw psi [rad]) is a cubic spline through the
/// rows, C2 (value, rate and acceleration continuous), with not-a-knot end conditions (the
/// third derivative continuous across the second and the last but one knot, so that a cubic is
/// reproduced exactly and no end value is imposed). The file format and its checks are
/// core/config/trajectory_file.hpp; this is the interpolation itself.
///
/// Error bound (Hall & Meyer 1976, J. Approx. Theory 16: the complete cubic spline of f on knots
/// at most h apart, f four times continuously differentiable):
///   |s - f| <= 5/384 h^4 M4,  |s' - f'| <= 1/24 h^3 M4,  |s'' - f''| <= 3/8 h^2 M4,
/// M4 = max |f''''|. The not-a-knot spline differs from the complete one by a spline whose
/// values at the knots are zero, which decays by 2 - sqrt(3) ~ 0.27 per knot from the ends
/// (de Boor, A Practical Guide to Splines, ch. V): where the first and last few rows are straight
/// flight (f a polynomial of degree <= 3 there) the bound holds over the whole table.
///
/// Attitude: R_WT = R_z(psi) R_y(theta) R_x(phi) (aerospace Euler sequence, yaw-pitch-roll), the
/// yaw unwrapped at load so that the spline never crosses +-180 deg by a jump. The angular
/// velocity in W is w = psi_dot e_z + theta_dot a_2 + phi_dot a_3 with a_2 = R_z(psi) e_y and
/// a_3 = R_z(psi) R_y(theta) e_x, and its derivative carries the turning of a_2 and a_3; both
/// are continuous because the angles are C2.
///
/// Evaluation is a binary search of the knot interval (O(log n), no allocation, noexcept):
/// ScenarioInputsAt() is a pure function of time, so a cursor is not kept.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/frames.hpp"

namespace aar {

/// Channels of a trajectory row: position in W [m], then the Euler angles [rad].
enum TrajectoryChannel : std::size_t {
  kTrajectoryNorth = 0,  ///< north [m]
  kTrajectoryEast,       ///< east [m]
  kTrajectoryDown,       ///< down [m]
  kTrajectoryRoll,       ///< roll phi [rad]
  kTrajectoryPitch,      ///< pitch theta [rad]
  kTrajectoryYaw,        ///< yaw psi, unwrapped [rad]
  kTrajectoryChannels    ///< number of channels [-]
};

/// Fewest rows a trajectory may have: a not-a-knot spline needs four [-].
inline constexpr std::size_t kMinTrajectoryRows = 4;

/// Hall-Meyer constants of the cubic spline's error bounds (position, rate, acceleration): the
/// error is at most the constant times h^4, h^3, h^2 times max |f''''| [-].
inline constexpr double kSplineValueErrorFactor = 5.0 / 384.0;
/// As kSplineValueErrorFactor, for the first derivative [-].
inline constexpr double kSplineRateErrorFactor = 1.0 / 24.0;
/// As kSplineValueErrorFactor, for the second derivative [-].
inline constexpr double kSplineAccelerationErrorFactor = 3.0 / 8.0;

/// One row of a trajectory: the six channels.
using TrajectoryRow = std::array<double, kTrajectoryChannels>;

/// The tanker's trajectory: knots and their spline second derivatives. Empty = the scenario's
/// analytic segments fly the tanker.
struct TankerTrajectory {
  std::string source;                 ///< file it came from
  std::vector<double> time_s;         ///< knot times from the first row (0 first), increasing [s]
  std::vector<TrajectoryRow> value;   ///< channel values at the knots [m, rad]
  std::vector<TrajectoryRow> second;  ///< spline second derivatives at the knots [m/s^2, rad/s^2]
  /// True when there is no trajectory.
  [[nodiscard]] bool empty() const noexcept { return time_s.empty(); }
  /// Time of the last knot [s].
  [[nodiscard]] double span_s() const noexcept { return time_s.empty() ? 0.0 : time_s.back(); }
};

/// Computes `second` from `time_s` and `value` (the not-a-knot spline of each channel). Requires
/// at least kMinTrajectoryRows strictly increasing times (checked by the file loader;
/// otherwise `second` is left empty and the trajectory is not used). Not real-time safe.
void FitTrajectory(TankerTrajectory& trajectory);

/// The tanker's motion from a trajectory at one time.
struct TrajectoryPose {
  Vec3 p_W = Vec3::Zero();       ///< reference point [m]
  Vec3 v_W = Vec3::Zero();       ///< its velocity [m/s]
  Vec3 a_W = Vec3::Zero();       ///< its acceleration [m/s^2]
  Quat q_WT = Quat::Identity();  ///< attitude, T -> W [-]
  Vec3 w_W = Vec3::Zero();       ///< angular velocity of T, in W [rad/s]
  Vec3 w_dot_W = Vec3::Zero();   ///< angular acceleration of T, in W [rad/s^2]
};

/// The spline's channel values, rates and second derivatives at `t_s` [s] (a fitted trajectory).
/// Before the first knot and after the last the channels go on at their end rates (position
/// and angles linear in time, zero second derivative). Real-time safe.
void SampleTrajectory(const TankerTrajectory& trajectory, double t_s, TrajectoryRow& value,
                      TrajectoryRow& rate, TrajectoryRow& second) noexcept;

/// The tanker's pose at `t_s` [s] from a fitted trajectory (SampleTrajectory, then the Euler
/// kinematics above). Real-time safe.
TrajectoryPose TrajectoryPoseAt(const TankerTrajectory& trajectory, double t_s) noexcept;

}  // namespace aar
