#pragma once
/// \file
/// What both hose simulators share to dock (docs/docking.md, "Integration"): the receiver's probe
/// in the hose frame A, the coupling state the outputs report, and the coupling spring that holds
/// the basket's coupling point at the latched probe.
///
/// Coupling spring. While latched, the coupling point x_0 is tied to the hold point p_h (the
/// probe's tip centre plus the capture offset, which the latch centres, CouplingOffsetAt) by a
/// stiff spring-damper F = k (p_h - x_0) + c (v_h - v_0) acting on the basket at x_0. The modal
/// model holds F constant over the frame and solves it implicitly from the frame's exact discrete
/// response to it (ImplicitCouplingForce: the end state is the state without the spring plus
/// D_x F, D_v F, the linear model's one-step response to a unit force at x_0, so the spring law
/// holds at the frame's end: backward Euler of the spring on the integrator's own map, stable at
/// every frame rate for any k, including the hose's stiff axial modes that a rigid-body
/// prediction G dt^2 / 2 gets wrong by orders of magnitude); the reference model evaluates it at
/// every stage of its adaptive integration (CouplingForceAt). c is critical for the basket's
/// effective mass at the end, 2 sqrt(k m_e). Valid while the probe stays within a few centimetres
/// of the coupling point (the release thresholds, 1800 N and 4500 N at 3e5 N/m, stretch it by 6 and
/// 15 mm). Real-time safe.

#include <array>
#include <cstdint>

#include "core/common/frames.hpp"
#include "core/drogue/docking.hpp"
#include "core/hose/hose_reel.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/sim_io.hpp"

namespace aar {

/// Speed at which the latch centres the nozzle: the capture offset between coupling point and tip
/// centre closes at this rate [m/s] (ASSUMPTION: a 15 mm capture offset centred in 0.6 s; at
/// 50 Hz it moves the hold point by 0.5 mm per frame, half the 1 mm no-jump allowance).
inline constexpr double kCouplingCentringSpeed_mps = 0.025;

/// The hold point's offset from the tip centre [m] and its rate [m/s], `since_s` [s] after it
/// was `offset0_A` [m]: it closes along itself at kCouplingCentringSpeed_mps, then stays zero.
/// Real-time safe.
void CouplingOffsetAt(const Vec3& offset0_A, double since_s, Vec3& offset_A, Vec3& rate_A) noexcept;

/// The probe of `receiver` (geometry `probe`, slot type `type`) at the frame start in the hose
/// frame A of `frame`: tip centre, velocity and acceleration relative to A, axis and angular
/// velocity (docs/docking.md, "Inputs"; the probe's own rotational acceleration is left out, and
/// so are A's own angular acceleration terms in a_AP). Kinematic (inverse mass 0). Real-time safe.
ProbeMotion ProbeMotionInA(const AircraftKinematics& receiver, const HoseFrame& frame,
                           const ProbeGeometry& probe, int type) noexcept;

/// Whether `in` carries any receiver (the nearest or another) [-]. Real-time safe.
bool AnyReceiver(const SimInputs& in) noexcept;

/// Whether every receiver of `in` has finite kinematics (KinematicsFinite) [-]. Real-time safe.
bool ReceiversFinite(const SimInputs& in) noexcept;

/// The probes of every receiver of `in` (the nearest, then the others; each of its receiver's
/// probe type, ProbeTypeOf) at the frame start in A, each in its docking slot of `di`
/// (ProbeMotionInA): a receiver keeps the slot that carried its id last frame (`last_ids`, 0:
/// unused), so that its contact episode, approach and latch go on whatever the order of the inputs;
/// the slot of `latch` stays its receiver's while that receiver is missing (inactive, the latch is
/// not handed to another); a new receiver takes the lowest slot nobody keeps; a repeated id or id 0
/// among the others is left out. Sets di.probe_count to kMaxDockingProbes (unused slots inactive,
/// id 0). Returns the active probes [-]. Real-time safe.
int ProbesInSlots(const SimInputs& in, const HoseFrame& frame, const DockingParams& params,
                  const std::array<std::uint32_t, kMaxDockingProbes>& last_ids,
                  const CouplingLatchState& latch, DockingInputs& di) noexcept;

/// The receiver ids of the slots of `state` (its episodes), for ProbesInSlots. Real-time safe.
std::array<std::uint32_t, kMaxDockingProbes> SlotIds(const DockingState& state) noexcept;

/// The coupling state reported for a docking phase (one to one). Real-time safe.
CouplingState CouplingStateOf(DockingPhase phase) noexcept;

/// Whether a probe at `probe` may touch the basket at coupling point `p_AD` within a frame of `dt`
/// [s] moving at relative speed `relative_speed_mps` [m/s]: the tip centre within the basket's
/// reach (approach radius, canopy and throat depth, the shaft's length and the frame's travel)
/// [-]. Real-time safe.
bool ProbeNearBasket(const DockingParams& params, const ProbeMotion& probe, const Vec3& p_AD,
                     double relative_speed_mps, double dt) noexcept;

/// The coupling spring's stiffness k [N/m] and damping c [N s/m] for a basket whose translational
/// mobility at the coupling point is `g_tt` [1/kg] (c critical for m_e = 3 / trace(g_tt)).
struct CouplingSpring {
  double stiffness = 3.0e5;  ///< k [N/m]
  double damping = 0.0;      ///< c [N s/m]
};

/// The spring of `params` (docking.contact.coupling_stiffness) for mobility `g_tt`. Real-time
/// safe.
CouplingSpring CouplingSpringFor(const DockingParams& params, const Mat3& g_tt) noexcept;

/// The constant force [N] on the basket over a frame that satisfies the spring law at the frame's
/// end, where x_0 = x_free + D_x F and v_0 = v_free + D_v F (the coupling point's position and
/// velocity at the end without the spring, and their response to a constant unit force [m/N,
/// m/(s N)]); `hold_end`, `hold_velocity_end` the hold point and its velocity there (all in A);
/// `preload_A` the spring's preload over the frame (CouplingPreloadAfter) [N]. For a rigid body
/// of mobility G over dt: D_x = G dt^2 / 2, D_v = G dt. Real-time safe.
Vec3 ImplicitCouplingForce(const CouplingSpring& spring, const Mat3& d_x, const Mat3& d_v,
                           const Vec3& x_free_end, const Vec3& v_free_end, const Vec3& hold_end,
                           const Vec3& hold_velocity_end,
                           const Vec3& preload_A = Vec3::Zero()) noexcept;

/// The spring's force [N] on the basket at coupling point `p_AD` moving at `v_AD`, held at `hold`
/// moving at `hold_velocity` (in A), with the preload `preload_A` [N]: F = preload + k (hold -
/// p) + c (hold_velocity - v). Real-time safe.
Vec3 CouplingForceAt(const CouplingSpring& spring, const Vec3& p_AD, const Vec3& v_AD,
                     const Vec3& hold, const Vec3& hold_velocity,
                     const Vec3& preload_A = Vec3::Zero()) noexcept;

/// Time constant with which the coupling spring's preload follows its force [s] (numerical, not
/// a property of the latch: ten periods of the spring on the basket, 2 pi / sqrt(k m_e) = 0.06 s
/// at 3e5 N/m and 30 kg, so the preload never feeds the spring's own oscillation).
inline constexpr double kCouplingPreloadTime_s = 0.1;

/// The coupling spring's preload [N] after a coupled frame of `dt` [s] whose end force was
/// `force_A` [N], from `preload_A` [N]: it follows the force, preload += (1 - e^{-dt/tau})
/// (force - preload), tau = kCouplingPreloadTime_s. At rest the preload carries the whole force,
/// so the spring's stretch and the coupling point's offset from the hold point vanish: the
/// latch, rigid in fact, holds the coupling point on the probe in the steady state, not F/k
/// short of it (the multiplier update of an augmented-Lagrangian penalty constraint; with the
/// damper, a PID hold, stable for tau well above the spring's period). Zero at capture and
/// release. Real-time safe.
Vec3 CouplingPreloadAfter(const Vec3& preload_A, const Vec3& force_A, double dt) noexcept;

/// The docking results a simulator publishes, carried in its state between steps (a value).
struct SimDockingReport {
  DockingPhase phase = DockingPhase::kFree;  ///< after the last step
  std::uint32_t coupled_receiver_id = 0;     ///< latched receiver (0: none)
  Vec3 contact_force_A = Vec3::Zero();       ///< mean contact and coupling force on the basket [N]
  DockingEventBuffer events;                 ///< the last step's events
  DockingCounters counters;                  ///< history
  /// Largest root tension since the last capture (the model's estimate; 0 before any) [N].
  double peak_tension_N = 0.0;
};

/// The rate [m/s] at which a latched probe moving at `v_probe_A` [m/s] closes on the hose root
/// along the hose's end tangent `end_tangent_A` (unit, from the root towards the end): the push-in
/// rate -v . t, + pushing in. Real-time safe.
double PushInRate(const Vec3& v_probe_A, const Vec3& end_tangent_A) noexcept;

/// What the slack monitor takes at the end of an accepted frame.
struct SlackMonitorInputs {
  double time_s = 0.0;               ///< the frame's end [s]
  double tension_root_N = 0.0;       ///< the model's root tension there [N]
  double push_in_rate_mps = 0.0;     ///< PushInRate of the latched probe there [m/s]
  Vec3 p_coupling_A = Vec3::Zero();  ///< the coupling point there [m]
};

/// The hose-whip monitor of a hose model whose reel moves the length itself (both simulators
/// integrate the reel with the hose; MonitorHoseSlack leaves the length alone):
/// MonitorHoseSlack (core/hose/hose_reel.hpp) on the frame's report and `in`. The hose is slack
/// when the root tension falls below the reel's slack tension or the probe pushes in faster than
/// the reel's take-up rate; the first slack frame of a coupled episode appends a
/// kHoseWhipWarning to report.events and counts it in `counters` (the model's history);
/// report.peak_tension_N keeps the largest root tension since the capture. A capture that warned
/// already (closure above the latch window) opens the episode warned, so one fast capture warns
/// once. Real-time safe.
void MonitorCoupledSlack(const HoseReelParams& reel, HoseReelState& state,
                         const SlackMonitorInputs& in, SimDockingReport& report,
                         DockingCounters& counters) noexcept;

/// Copies `report` into the docking fields of `outputs` (coupling, events, counters). Real-time
/// safe.
void PublishDocking(const SimDockingReport& report, SimOutputs& outputs) noexcept;

}  // namespace aar
