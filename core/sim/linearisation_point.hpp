#pragma once
/// \file
/// The flight condition the modal model is linearised about, and the rule that decides when to
/// re-linearise it (DESIGN §4.9: "When the flight condition or the hose length changes, the model
/// is re-linearised off the real-time thread and swapped in at a step boundary").
///
/// The rule (shared by aar_sim and aar_node, which must reproduce it frame for frame so that
/// lock-step runs stay bit-identical):
///   after step k, with P_model the point of the model that took step k and P_meas =
///   ModalSimulator::MeasuredLinearisationPoint() after that step: update the trigger with
///   RelinearisationDeparture(P_model, P_meas, params) (hysteresis, below); if it is due, build
///   ModalSimulator(params, P_meas), AdoptState() the running one into it and step k + 1 with
///   the new one (core/sim/relinearising_simulator.hpp, RelinearisationDue).
/// The measured point is the slow flight condition, not the oscillation: the exit's acceleration
/// in A, the true airspeed, the sideslip, the heading rate and the pressure altitude through two
/// cascaded first-order low-pass stages of time constant tau / 2 each (FlightConditionFilter),
///   tau = max(params.filter_time_s, params.filter_mode_periods / f_1),
/// f_1 the lowest natural frequency of the model (ModalSimModel::filter_time_s()): a mean over
/// the hose's own response time (mean delay tau). An input oscillating at f passes with the gain
/// 1 / (1 + (pi f tau)^2): with filter_mode_periods >= 1, at most 1 / (1 + pi^2) = 0.092 for
/// f >= f_1 (a single first-order stage of the same delay passes 1 / sqrt(1 + 4 pi^2) = 0.157,
/// and falls off as 1/f instead of 1/f^2). The filter states live in the simulator's state value
/// (Snapshot/Restore).
///
/// Hysteresis (RelinearisationTrigger): a departure arms the trigger when it crosses its
/// threshold (RelinearisationDeparture >= 1) and disarms it when it falls below
/// params.release_fraction of it; the swap is made once the trigger has stayed armed for
/// params.hold_s and at least params.min_interval_s has passed since the last swap. A measured
/// condition that swings across a threshold and back (the residue of an oscillation) never stays
/// armed; a lasting change (a turn, a speed change) is followed after the hold.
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

/// The flight condition's slowly varying quantities: the filter's input and each stage's output.
struct FlightConditionValues {
  Vec3 a_A = Vec3::Zero();           ///< acceleration of the exit, in A [m/s^2]
  double true_airspeed_mps = 0.0;    ///< TAS [m/s]
  double sideslip_rad = 0.0;         ///< beta [rad]
  double pressure_altitude_m = 0.0;  ///< [m]
  double heading_rate_radps = 0.0;   ///< psi_dot of frame A [rad/s]
};

/// Two cascaded first-order low-pass stages of the flight condition (a plain value): `first`
/// follows the input, `mean` follows `first`; `mean` is the measured condition.
struct FlightConditionFilter {
  FlightConditionValues first;  ///< the first stage's output
  FlightConditionValues mean;   ///< the second stage's output: the measured condition
};

/// A filter at rest at `values` (both stages). Real-time safe.
FlightConditionFilter FilterAtRest(const FlightConditionValues& values) noexcept;

/// The filter's time constant tau = max(filter_time_s, filter_mode_periods / f_1) [s] for the
/// lowest natural frequency f_1 [Hz] of a model (f_1 <= 0 or non-finite: filter_time_s).
/// Real-time safe.
double FilterTimeConstant(const RelinearisationParams& params, double lowest_mode_hz) noexcept;

/// One step of `dt_s` [s] of both stages towards `input`, each stage x += dt / (tau/2 + dt)
/// (u - x) (backward Euler of (tau/2) x' = u - x: stable for every dt, gain 1 at rest), `tau_s`
/// from FilterTimeConstant. Real-time safe.
void AdvanceFilter(const FlightConditionValues& input, double dt_s, double tau_s,
                   FlightConditionFilter& filter) noexcept;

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

/// The largest departure of `measured` from `model` in units of its threshold [-]: the maximum
/// of |Delta TAS| / airspeed_change_mps, the apparent gravity's turn / gravity_direction_change,
/// its magnitude's relative change / load_factor_change and |Delta rho| / rho_model /
/// density_change; infinity for a different hose length (by more than 1e-9 L) or when a
/// threshold is 0 and its quantity changed; 0 when !params.enabled. Real-time safe.
double RelinearisationDeparture(const LinearisationPoint& model, const LinearisationPoint& measured,
                                const RelinearisationParams& params) noexcept;

/// True when `measured` departs from `model` by more than a threshold: |Delta TAS| >
/// airspeed_change_mps, the apparent gravity turned by more than gravity_direction_change_rad or
/// its magnitude changed by more than load_factor_change of the model's,
/// |Delta rho| / rho_model > density_change, or a different hose length (by more than 1e-9 L).
/// False when !params.enabled. Equal to RelinearisationDeparture() > 1. The hysteresis and the
/// minimum interval are the trigger's (see the file comment).
/// Real-time safe.
bool NeedsRelinearisation(const LinearisationPoint& model, const LinearisationPoint& measured,
                          const RelinearisationParams& params) noexcept;

}  // namespace aar
