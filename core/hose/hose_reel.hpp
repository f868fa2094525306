#pragma once
/// \file
/// The hose reel (hose drum unit) as a constant-tension take-up, with slack detection for the
/// hose-whip warning (DESIGN §4.11: "the hose reel takes up slack with a finite response;
/// too fast a closure makes slack and a hose whip").
///
/// Model. The reel holds the root tension T at its set value T_s by paying hose out (T > T_s) or
/// taking it up (T < T_s) at the rate
///   \dot L = (T - T_s) / (k_d \tau),   -\dot L_{in} \le \dot L \le \dot L_{out},
///   L_{min} \le L \le L_{max},
/// a proportional tension regulator: against a hose whose root tension falls with its length at
/// k = -\partial T / \partial L (a held hose sags more when longer; k_d the design value of k), the
/// tension error relaxes as e^{-(k/k_d) t/\tau}, so \tau is the response time at the design
/// stiffness. Free trail: the drag holds T above T_s and the reel against its full-trail stop
/// L_max; a probe that pushes the basket in unloads the hose, T falls below T_s and the reel
/// takes up, at most at \dot L_{in}.
/// Integration: exact over a frame for the tension linearised in L about the frame start,
/// T(L) = T_0 - k (L - L_0) (linearly implicit in the hose's response): a rate-limited phase at
/// constant rate while |T - T_s| > k_d \tau \dot L_{lim}, then the exponential phase, both stopped
/// at the travel stops. Exact for the linearised tension at every dt and every k >= 0, so
/// unconditionally stable.
/// Slack and whip (while coupled): the hose is slack when T < T_slack or when the coupling closes
/// on the root faster than the reel can take up (push-in rate > \dot L_{in}); the first frame of a
/// slack episode raises kHoseWhipWarning; the warning re-arms once T >= T_rearm with the push-in
/// within the reel's rate. The peak root tension since the capture is kept (the reference model
/// shows the whip's tension spike; a modal tension estimate does not resolve it).
///
/// Sources: constant-tension hose drum units with a hose response system, as in the probe/drogue
/// guidance of the Aerial Refueling Systems Advisory Group (ARSAG document 04-06-18, 2018); the
/// numbers are configuration with ASSUMPTION values (config/c130_gripen.yaml).
/// Valid range: any tension and stiffness k >= 0; the length between its stops.
/// Time step: none (exact). Real-time safe (noexcept, no allocation).

#include <cstdint>

#include "core/common/frames.hpp"
#include "core/drogue/coupling_events.hpp"

namespace aar {

/// Reel parameters (validated, immutable).
struct HoseReelParams {
  double set_tension = 1100.0;      ///< T_s [N]
  double response_time = 0.1;       ///< tau, at the design stiffness [s]
  double design_stiffness = 500.0;  ///< k_d = -dT/dL of the held hose [N/m]
  double max_take_up_rate = 1.5;    ///< \dot L_in [m/s]
  double max_pay_out_rate = 1.5;    ///< \dot L_out [m/s]
  double min_length = 24.0;         ///< L_min, the take-up stop [m]
  double max_length = 30.0;         ///< L_max, the full-trail stop [m]
  double slack_tension = 300.0;     ///< T_slack [N]
  double rearm_tension = 550.0;     ///< T_rearm [N]
};

/// "" when `params` are usable, otherwise one line naming the first bad value.
const char* CheckHoseReelParams(const HoseReelParams& params) noexcept;

/// The reel's state, a copyable value.
struct HoseReelState {
  double length = 30.0;       ///< deployed length L [m]
  double rate = 0.0;          ///< \dot L at the end of the last step, + paying out [m/s]
  bool coupled = false;       ///< a probe was latched last frame
  bool slack = false;         ///< the hose was slack last frame
  bool warned = false;        ///< a whip warning was raised in this slack episode
  double peak_tension = 0.0;  ///< largest root tension since the capture [N]
};

/// The reel at full trail, at rest.
HoseReelState HoseReelAtTrail(const HoseReelParams& params) noexcept;

/// What one reel step takes.
struct HoseReelInputs {
  double time_s = 0.0;          ///< simulation time at the frame start [s]
  double tension_root_N = 0.0;  ///< root tension T_0 from the hose model [N]
  /// k = -dT/dL of the hose as it hangs now (the hose model's linearisation) [N/m]
  double tension_stiffness_N_per_m = 0.0;
  bool coupled = false;              ///< a probe is latched
  double push_in_rate_mps = 0.0;     ///< rate the coupling closes on the root, + pushing in [m/s]
  std::uint32_t receiver_id = 0;     ///< the latched receiver (for the event)
  Vec3 p_coupling_A = Vec3::Zero();  ///< the coupling point (for the event) [m]
};

/// Outcome of a reel step.
enum class HoseReelStatus {
  kOk,        ///< stepped
  kBadInput,  ///< an input was not finite or negative stiffness or dt <= 0: nothing done
};

/// What one reel step gives back.
struct HoseReelOutputs {
  double length_change_m = 0.0;  ///< L change over the frame [m]
  double tension_end_N = 0.0;    ///< T at the frame end for the linearised tension [N]
  bool at_stop = false;          ///< the reel ended on a travel stop
  bool slack = false;            ///< the hose is slack this frame (coupled only)
  bool whip_warning = false;     ///< a whip warning was raised this frame
};

/// What the slack monitor found in one frame.
struct HoseSlackOutcome {
  bool slack = false;         ///< the hose is slack this frame (coupled only)
  bool whip_warning = false;  ///< a whip warning was raised this frame
};

/// The slack and whip monitor of the file comment alone, for one frame with the inputs `in`
/// (time, coupling, root tension, push-in rate, receiver, coupling point; the stiffness is not
/// used): updates the slack episode and the peak tension of `state` (its length untouched) and
/// pushes a kHoseWhipWarning to `events` at the first slack frame of an episode. StepHoseReel
/// runs it after moving the reel; a hose model that keeps its length (the reel not in the loop)
/// runs it alone. Real-time safe.
HoseSlackOutcome MonitorHoseSlack(const HoseReelParams& params, HoseReelState& state,
                                  const HoseReelInputs& in, DockingEventBuffer& events) noexcept;

/// The reel's instantaneous rate [m/s] (+ paying out) at length `length_m` [m], for a hose model
/// that integrates the reel with its own state: the law of the file comment solved with the root
/// tension's own response to the rate, T = T_0 - a \dot L (T_0 `tension_root_N` [N] at \dot L = 0,
/// a = `tension_per_rate` >= 0 [N s/m]: the hose's instantaneous resistance to being reeled), so
///   \dot L = clamp(g (T_0 - T_s) / (1 + g a), -\dot L_{in}, \dot L_{out}),  g = 1/(k_d \tau),
/// the unique solution of \dot L = clamp(g (T_0 - a \dot L - T_s)); towards a travel stop the
/// limit is also the distance left over \tau (a soft stop: the rate is continuous in L, zero on
/// the stop). Real-time safe.
[[nodiscard]] double HoseReelRate(const HoseReelParams& params, double length_m,
                                  double tension_root_N, double tension_per_rate) noexcept;

/// One reel frame of `dt` [s]; a whip warning goes to `events`. Real-time safe.
HoseReelStatus StepHoseReel(const HoseReelParams& params, HoseReelState& state,
                            const HoseReelInputs& in, double dt, HoseReelOutputs& out,
                            DockingEventBuffer& events) noexcept;

}  // namespace aar
