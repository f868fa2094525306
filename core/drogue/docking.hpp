#pragma once
/// \file
/// Docking of one basket with up to eight receivers' probes, one frame at a time (DESIGN §4.11):
/// the contact of every tracked probe (core/drogue/docking_contact.hpp), the latch
/// (core/drogue/coupling_latch.hpp: capture, disconnect, breakaway; the first capture wins, the
/// others only touch), the contact episodes that become kContact events, and the approaches
/// that end without a capture (missed approaches). The hose models call it before their step
/// and take the contact loads and the coupling from it; the node publishes its events.
///
/// Per frame: (1) while coupled, the release rule on the coupling's force on the probe; (2) the
/// contact step of every active probe but the latched one, capture armed while nothing is
/// latched and for probes that have left the throat since their last release; (3) a capture
/// latches; (4) a probe's contact episode starts with its first touching frame and ends with the
/// first frame without contact (or with its capture): one kContact event with the onset time,
/// surface, closure speed, impulse and peak force; (5) a probe is on an approach while its tip
/// centre is within `approach_radius` of the rim centre; leaving without a capture is a missed
/// approach.
///
/// While coupled the caller gives the basket as the coupling holds it (its mobility with the hose
/// end held at the probe, see docs/docking.md), so that other probes still touch it.
/// Valid range and step limit: those of the contact model. Real-time safe (noexcept, no
/// allocation).

#include <array>
#include <cstdint>

#include "core/drogue/coupling_events.hpp"
#include "core/drogue/coupling_latch.hpp"
#include "core/drogue/docking_contact.hpp"

namespace aar {

/// Docking parameters (validated, immutable).
struct DockingParams {
  DockingContactParams contact;  ///< shapes and the contact law
  CouplingLatchParams latch;     ///< capture window and release thresholds
  double approach_radius = 1.5;  ///< tip centre within this of the rim centre: an approach [m]
  /// Receivers whose probe is of a type other than 0, by AircraftState id (0: unused entry) [-].
  std::array<std::uint32_t, kMaxDockingProbes> typed_receiver_ids{};
  /// Their probe types, indices into contact.probe_types (in [1, probe_type_count)) [-].
  std::array<int, kMaxDockingProbes> typed_receiver_types{};
};

/// "" when `params` are usable, otherwise one line naming the first bad value.
const char* CheckDockingParams(const DockingParams& params) noexcept;

/// The probe type of receiver `receiver_id` [-]: its entry of typed_receiver_ids, else 0.
/// Real-time safe.
int ProbeTypeOf(const DockingParams& params, std::uint32_t receiver_id) noexcept;

/// The coupling state of the basket.
enum class DockingPhase : std::uint8_t {
  kFree,     ///< no probe touches it
  kContact,  ///< a probe touches the canopy, rim, throat or seat
  kCoupled,  ///< a probe is latched
};

/// Name of a phase ("free", "contact", "coupled").
const char* DockingPhaseName(DockingPhase phase) noexcept;

/// What one docking step takes.
struct DockingInputs {
  double time_s = 0.0;  ///< simulation time at the frame start [s]
  BasketMotion basket;  ///< the basket at the frame start (held by the coupling when coupled)
  int probe_count = 0;  ///< probes in use [-]
  std::array<ProbeMotion, kMaxDockingProbes> probes{};  ///< the receivers' probes (active flag)
  std::array<std::uint32_t, kMaxDockingProbes> receiver_ids{};  ///< their receivers
  /// While coupled: the force of the coupling on the latched probe at the frame start (from the
  /// hose model) [N].
  Vec3 coupling_force_on_probe_A = Vec3::Zero();
};

/// One probe's bookkeeping between frames.
struct ProbeEpisode {
  std::uint32_t receiver_id = 0;  ///< receiver of the slot (a change resets the slot)
  bool in_contact = false;        ///< a contact episode is running
  DockingEvent contact;           ///< the running episode (its kContact event when it ends)
  Vec3 impulse_A = Vec3::Zero();  ///< its impulse so far [N s]
  bool in_approach = false;       ///< the tip is within the approach radius
  bool captured = false;          ///< this approach ended in a capture
  bool rearm_blocked = false;     ///< released: may not latch until it has left the throat
};

/// Counters of the docking history (for NodeHealth and summaries).
struct DockingCounters {
  std::uint64_t contacts = 0;           ///< contact episodes [-]
  std::uint64_t captures = 0;           ///< captures [-]
  std::uint64_t disconnects = 0;        ///< normal disconnects [-]
  std::uint64_t breakaways = 0;         ///< breakaways [-]
  std::uint64_t whip_warnings = 0;      ///< whip warnings, at capture or by slack [-]
  std::uint64_t missed_approaches = 0;  ///< approaches left without a capture [-]
  std::uint64_t dropped_events = 0;     ///< events lost to a full frame buffer [-]
  std::uint64_t substep_limited = 0;    ///< frames whose contact hit the sub-step budget [-]
};

/// The docking state, a copyable value.
struct DockingState {
  DockingContactState contact;                             ///< canopy sides
  CouplingLatchState latch;                                ///< the latch
  std::array<ProbeEpisode, kMaxDockingProbes> episodes{};  ///< per probe slot
  DockingCounters counters;                                ///< history
};

/// Scratch of a docking step.
struct DockingWorkspace {
  DockingContactWorkspace contact;  ///< the contact step's scratch
  DockingContactResult result;      ///< its last result
};

/// What one docking step gives back.
struct DockingOutputs {
  DockingPhase phase = DockingPhase::kFree;                         ///< after the frame
  DockingContactStatus contact_status = DockingContactStatus::kOk;  ///< the contact step's
  int substeps = 0;                            ///< contact sub-steps this frame [-]
  ContactLoads loads;                          ///< contact loads on the basket this frame
  int coupled_probe = -1;                      ///< latched probe slot (-1: none) [-]
  std::uint32_t coupled_receiver_id = 0;       ///< its receiver (0: none)
  bool captured = false;                       ///< a capture happened this frame
  double capture_time_s = 0.0;                 ///< when [s]
  LatchRelease release = LatchRelease::kNone;  ///< a release this frame
  /// Coupled: where the coupling is held, the latched tip centre at the frame start (in the
  /// frame of the capture: at the crossing) [m].
  Vec3 p_hold_A = Vec3::Zero();
  DockingEventBuffer events;  ///< this frame's events, in order
};

/// One docking frame of `dt` [s] (see the file comment). Returns the contact step's status; on
/// kBadInput or kNonFinite nothing changes but the counters. Real-time safe.
DockingContactStatus StepDocking(const DockingParams& params, DockingState& state,
                                 DockingWorkspace& workspace, const DockingInputs& in, double dt,
                                 DockingOutputs& out) noexcept;

}  // namespace aar
