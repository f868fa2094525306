#include "core/hose/hose_reel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aar {
namespace {

/// lambda t below which the exponential phase is taken as linear (1 - e^{-x} = x to 5e-13
/// relative) [-].
constexpr double kLinearPhase = 1e-12;

/// The reel's length and tension error while it moves within one frame.
struct ReelMotion {
  double length = 0.0;   // L [m]
  double error = 0.0;    // T - T_s for the linearised tension [N]
  bool stopped = false;  // on a travel stop
};

/// Moves by dl with tension stiffness k, stopping at the travel stops.
void Move(const HoseReelParams& p, double k, double dl, ReelMotion& m) noexcept {
  const double target = m.length + dl;
  const double clamped = std::clamp(target, p.min_length, p.max_length);
  if (clamped != target) m.stopped = true;
  m.error -= k * (clamped - m.length);
  m.length = clamped;
}

}  // namespace

const char* CheckHoseReelParams(const HoseReelParams& p) noexcept {
  if (!(p.set_tension > 0.0 && std::isfinite(p.set_tension))) return "set tension must be > 0 N";
  if (!(p.response_time > 0.0 && std::isfinite(p.response_time))) {
    return "response time must be > 0 s";
  }
  if (!(p.design_stiffness > 0.0 && std::isfinite(p.design_stiffness))) {
    return "design stiffness must be > 0 N/m";
  }
  if (!(p.max_take_up_rate > 0.0 && std::isfinite(p.max_take_up_rate))) {
    return "take-up rate must be > 0 m/s";
  }
  if (!(p.max_pay_out_rate > 0.0 && std::isfinite(p.max_pay_out_rate))) {
    return "pay-out rate must be > 0 m/s";
  }
  if (!(p.min_length > 0.0 && p.min_length < p.max_length && std::isfinite(p.max_length))) {
    return "reel travel must satisfy 0 < min length < max length";
  }
  if (!(p.slack_tension >= 0.0 && p.slack_tension < p.rearm_tension)) {
    return "slack tension must be >= 0 N and below the re-arm tension";
  }
  if (!(p.rearm_tension <= p.set_tension)) return "re-arm tension must not exceed the set tension";
  return "";
}

HoseReelState HoseReelAtTrail(const HoseReelParams& params) noexcept {
  HoseReelState s;
  s.length = params.max_length;
  return s;
}

HoseSlackOutcome MonitorHoseSlack(const HoseReelParams& p, HoseReelState& state,
                                  const HoseReelInputs& in, DockingEventBuffer& events) noexcept {
  HoseSlackOutcome out;
  if (in.coupled) {
    if (!state.coupled) {
      state.peak_tension = in.tension_root_N;
      state.warned = false;
    }
    state.peak_tension = std::max(state.peak_tension, in.tension_root_N);
    out.slack = in.tension_root_N < p.slack_tension || in.push_in_rate_mps > p.max_take_up_rate;
    if (out.slack && !state.warned) {
      DockingEvent e;
      e.kind = DockingEventKind::kHoseWhipWarning;
      e.time_s = in.time_s;
      e.receiver_id = in.receiver_id;
      e.closure_speed_mps = in.push_in_rate_mps;
      e.p_A = in.p_coupling_A;
      e.p_coupling_A = in.p_coupling_A;
      e.force_N = in.tension_root_N;
      events.Push(e);
      state.warned = true;
      out.whip_warning = true;
    } else if (state.warned && !out.slack && in.tension_root_N >= p.rearm_tension) {
      state.warned = false;
    }
  } else {
    state.warned = false;
  }
  state.coupled = in.coupled;
  state.slack = out.slack;
  return out;
}

double HoseReelRate(const HoseReelParams& p, double length_m, double tension_root_N,
                    double tension_per_rate) noexcept {
  const double gain = 1.0 / (p.design_stiffness * p.response_time);  // [m/s per N]
  // soft stops: towards a stop at most the distance left per response time, so the rate is
  // continuous in the length (an implicit integrator sees no jump at the stop)
  const double out =
      std::min(p.max_pay_out_rate, std::max(p.max_length - length_m, 0.0) / p.response_time);
  const double in =
      std::min(p.max_take_up_rate, std::max(length_m - p.min_length, 0.0) / p.response_time);
  const double rate = std::clamp(
      gain * (tension_root_N - p.set_tension) / (1.0 + gain * std::max(tension_per_rate, 0.0)), -in,
      out);
  return std::isfinite(rate) ? rate : 0.0;
}

HoseReelStatus StepHoseReel(const HoseReelParams& p, HoseReelState& state, const HoseReelInputs& in,
                            double dt, HoseReelOutputs& out, DockingEventBuffer& events) noexcept {
  out = HoseReelOutputs{};
  const double k = in.tension_stiffness_N_per_m;
  if (!(std::isfinite(dt) && dt > 0.0 && std::isfinite(in.tension_root_N) && std::isfinite(k) &&
        k >= 0.0 && std::isfinite(in.push_in_rate_mps) && std::isfinite(in.time_s) &&
        in.p_coupling_A.allFinite())) {
    return HoseReelStatus::kBadInput;
  }
  const double gain = 1.0 / (p.design_stiffness * p.response_time);  // [m/s per N]
  ReelMotion m;
  m.length = std::clamp(state.length, p.min_length, p.max_length);
  m.error = in.tension_root_N - p.set_tension;
  double left = dt;
  // rate-limited phase: constant rate until the error is within the limits' band
  const double band_out = p.max_pay_out_rate / gain;
  const double band_in = -p.max_take_up_rate / gain;
  if (m.error > band_out || m.error < band_in) {
    const double rate = m.error > band_out ? p.max_pay_out_rate : -p.max_take_up_rate;
    const double excess = m.error > band_out ? m.error - band_out : band_in - m.error;
    const double t_band =
        k > 0.0 ? excess / (k * std::abs(rate)) : std::numeric_limits<double>::infinity();
    const double tau = std::min(t_band, left);
    Move(p, k, rate * tau, m);
    left -= tau;
  }
  // proportional phase: the error relaxes as exp(-k g t), the length moves g e (1 - e^{-kgt})/(kg)
  if (!m.stopped && left > 0.0) {
    const double lambda = k * gain;
    const double x = lambda * left;
    const double dl =
        x < kLinearPhase ? gain * m.error * left : -gain * m.error * std::expm1(-x) / lambda;
    const double before = m.error;
    Move(p, k, dl, m);
    if (!m.stopped && x >= kLinearPhase) m.error = before * std::exp(-x);  // the same, exactly
  }
  out.length_change_m = m.length - state.length;
  out.tension_end_N = p.set_tension + m.error;
  out.at_stop = m.stopped || m.length == p.min_length || m.length == p.max_length;
  state.length = m.length;
  state.rate =
      m.stopped ? 0.0 : std::clamp(gain * m.error, -p.max_take_up_rate, p.max_pay_out_rate);

  const HoseSlackOutcome slack = MonitorHoseSlack(p, state, in, events);
  out.slack = slack.slack;
  out.whip_warning = slack.whip_warning;
  return HoseReelStatus::kOk;
}

}  // namespace aar
