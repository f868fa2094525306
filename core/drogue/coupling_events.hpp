#pragma once
/// \file
/// Docking events as plain values (DESIGN §4.11: "every transition is an event"): what the latch
/// state machine (core/drogue/coupling_latch.hpp), the contact bookkeeping
/// (core/drogue/docking.hpp) and the reel's slack detector (core/hose/hose_reel.hpp) report,
/// ready to become `aar/CouplingEvent` samples. Positions are in
/// the hose frame A (from the hose exit); a caller publishing in W converts them. A fixed-capacity
/// buffer collects the events of one frame. Real-time safe (no allocation).

#include <array>
#include <cstdint>

#include "core/common/frames.hpp"
#include "core/drogue/docking_geometry.hpp"

namespace aar {

/// Kind of a coupling event (the order of aar::CouplingEventKind in idl/aar.idl).
enum class DockingEventKind : std::uint8_t {
  kContact,          ///< a contact episode of a probe with the basket (rim, canopy, throat, seat)
  kCapture,          ///< the probe latched in the coupling: coupled
  kDisconnect,       ///< a back-out released the latch at the pull-out force
  kBreakaway,        ///< an angled or excessive pull released the latch
  kHoseWhipWarning,  ///< slack beyond the reel's take-up (or a capture above the closure window)
};

/// Name of an event kind ("contact", "capture", ...).
const char* DockingEventKindName(DockingEventKind kind) noexcept;

/// One docking event.
struct DockingEvent {
  DockingEventKind kind = DockingEventKind::kContact;  ///< what happened
  double time_s = 0.0;                                 ///< when (for a contact: its onset) [s]
  std::uint32_t receiver_id = 0;                       ///< the receiver involved (0: none)
  /// Closure speed [m/s]: contact, the approach speed along the surface normal at the onset;
  /// capture, the probe's speed into the coupling along the basket axis; release, the same
  /// (negative: backing out); whip warning, the rate at which the coupling closes on the root.
  double closure_speed_mps = 0.0;
  Vec3 p_A = Vec3::Zero();           ///< where: the first contact point, or the coupling point [m]
  Vec3 p_coupling_A = Vec3::Zero();  ///< the basket's coupling point x_0 at the event [m]
  /// Force [N]: contact, the peak normal force; capture, 0; release, the pull on the probe
  /// that released it; whip warning, the root tension when the slack was detected.
  double force_N = 0.0;
  BasketFeature location = BasketFeature::kNone;  ///< contact: the surface first touched
  ProbePart probe_part = ProbePart::kTip;         ///< contact: the part of the probe
  double impulse_Ns = 0.0;                        ///< contact: |impulse| over the episode [N s]
  double duration_s = 0.0;                        ///< contact: episode length [s]
  double offset_m = 0.0;   ///< capture: the tip centre's distance from the basket axis [m]
  double angle_rad = 0.0;  ///< release: the pull's angle from the basket axis [rad]
  bool whip_risk = false;  ///< capture: closure above the latch window (hose whip risk)
};

/// Capacity of one frame's event buffer [-]: up to 8 probes each ending a contact episode, one
/// capture with its whip warning, one release, one reel warning, with room to spare.
inline constexpr int kMaxFrameEvents = 32;

/// The events of one frame, in the order they happened; a full buffer counts what it drops.
struct DockingEventBuffer {
  std::array<DockingEvent, kMaxFrameEvents> events{};  ///< events (count) [-]
  int count = 0;                                       ///< events held [-]
  int dropped = 0;                                     ///< events lost to a full buffer [-]

  /// Appends `event`; false (and counted in `dropped`) when full. Real-time safe.
  bool Push(const DockingEvent& event) noexcept;
  /// Empties the buffer (the drop count too). Real-time safe.
  void Clear() noexcept;
};

}  // namespace aar
