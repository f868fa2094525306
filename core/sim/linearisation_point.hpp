#pragma once
/// \file
/// The flight condition the modal model is linearised about, and the rule that decides when to
/// re-linearise it (DESIGN §4.9: "When the flight condition or the hose length changes, the model
/// is re-linearised off the real-time thread and swapped in at a step boundary").
///
/// The rule (shared by aar_sim and aar_node, which must reproduce it frame for frame so that
/// lock-step runs stay bit-identical):
///   after step k, with P_model the point of the model that took step k and P_meas =
///   ModalSimulator::MeasuredLinearisationPoint() after that step: if
///   NeedsRelinearisation(P_model, P_meas, params) and the simulated time since the last swap
///   (or since the start) is at least params.min_interval_s, build ModalSimulator(params, P_meas),
///   AdoptState() the running one into it and step k + 1 with the new one.
/// The measured point is the output of first-order low-pass filters (time constant
/// params.filter_time_s) of the exit's acceleration in A, the true airspeed, the sideslip and the
/// pressure altitude; the filter states live in the simulator's state value (Snapshot/Restore).
///
/// Apparent gravity: frame A is carried by the tanker and accelerates with its exit at a_A, so the
/// hose's equilibrium in A is that of gravity g_0 z - a_A (a level turn at bank phi tilts it by
/// phi about the flight direction and scales it by 1/cos(phi); a speed change tilts it fore and
/// aft). The model linearised about a point takes g_0 z - apparent_gravity_A as the steady part of
/// the exit's acceleration and is forced only by the departure from it. Its steady state also
/// turns with frame A at the point's heading rate: the air meets a point p fixed in A at the
/// flow velocity minus psi_dot z x p (0.7 m/s across the basket in a 15 deg turn). The
/// centrifugal acceleration psi_dot^2 |p| (2e-3 g) stays in the forcing.

#include "core/common/frames.hpp"
#include "core/common/units.hpp"
#include "core/sim/sim_io.hpp"
#include "core/sim/sim_params.hpp"

namespace aar {

/// A flight condition to linearise about (a plain value).
struct LinearisationPoint {
  double true_airspeed_mps = 110.0;     ///< tanker true airspeed [m/s]
  double pressure_altitude_m = 3048.0;  ///< pressure altitude [m]
  double density_kg_per_m3 = 0.905;     ///< air density at that altitude [kg/m^3]
  double viscosity_Pa_s = 1.69e-5;      ///< dynamic viscosity at that altitude [Pa s]
  double sideslip_rad = 0.0;            ///< tanker sideslip beta [rad]
  Vec3 apparent_gravity_A = Vec3(0.0, 0.0, kStandardGravity);  ///< g_0 z - a_A, in A [m/s^2]
  double heading_rate_radps = 0.0;  ///< rate of turn psi_dot of frame A [rad/s]
  double hose_length_m = 30.0;      ///< deployed hose length L [m]
};

/// Steady straight and level flight at the configured condition (params.flight, the atmosphere,
/// the hose length): the point every simulator starts from. Not real-time safe (nothing
/// allocates, but it is a start-up function).
LinearisationPoint ConfiguredLinearisationPoint(const HoseSimParams& params);

/// The tanker attitude that goes with `point`: roll phi = atan2(-g_y, g_z) of the apparent gravity
/// (a coordinated turn keeps it in the body's x-z plane), pitch by flight.angle_of_attack_rad,
/// heading north, turning at the point's heading rate; TAS, sideslip and altitude from the point,
/// the velocity horizontal. For the configured point this equals SteadyFlightInputs(flight).
/// Real-time safe.
AircraftKinematics LinearisationTanker(const FlightCondition& flight,
                                       const LinearisationPoint& point) noexcept;

/// Angle between two apparent-gravity vectors [rad] (0 when either is zero). Real-time safe.
double GravityDirectionChange(const Vec3& a, const Vec3& b) noexcept;

/// True when `measured` departs from `model` by more than a threshold: |Delta TAS| >
/// airspeed_change_mps, the apparent gravity turned by more than gravity_direction_change_rad or
/// its magnitude changed by more than load_factor_change of the model's,
/// |Delta rho| / rho_model > density_change, or a different hose length (by more than 1e-9 L).
/// False when !params.enabled. The minimum interval is the caller's (see the file comment).
/// Real-time safe.
bool NeedsRelinearisation(const LinearisationPoint& model, const LinearisationPoint& measured,
                          const RelinearisationParams& params) noexcept;

}  // namespace aar
