#pragma once
/// \file
/// Test support for docking: a receiver's probe flown in the hose frame A against the basket of a
/// modal or reference simulator in steady straight flight, and a log of the docking events.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/hose/steady_state.hpp"
#include "core/sim/hose_environment.hpp"
#include "core/sim/modal_simulator.hpp"
#include "core/sim/reference_simulator.hpp"
#include "core/sim/simulator.hpp"
#include "tests/support/test_config.hpp"

namespace aar::test {

/// A probe flown in the hose frame A against the basket of a modal simulator in steady straight
/// flight: the pilot keeps the tip on the basket's axis line (plus an offset) until it is
/// `lock_m` behind the coupling point, then flies straight on.
class DockingRun {
 public:
  /// A simulator of `kind` on the test configuration with `overrides`.
  explicit DockingRun(const std::vector<std::string>& overrides = {},
                      HoseModelKind kind = HoseModelKind::kModal)
      : config_(TestConfig(overrides)),
        params_(HoseSimParamsFromConfig(config_)),
        sim_(kind == HoseModelKind::kModal
                 ? std::unique_ptr<HoseSimulator>(std::make_unique<ModalSimulator>(params_))
                 : std::unique_ptr<HoseSimulator>(std::make_unique<ReferenceSimulator>(params_))),
        base_(SteadyFlightInputs(FlightConditionFromConfig(config_))) {
    const HoseEnvironment env(params_.environment);
    frame0_ = env.Frame(base_.tanker, env.MakeState());
    tip_R_ = TipOf(kReceiverId);
    second_tip_R_ = TipOf(kSecondReceiverId);
    const SimOutputs& o = sim_->outputs();
    R_AD0_ = frame0_.R_WA.transpose() * o.q_WD.toRotationMatrix();
  }

  /// One frame with the tip at `p_AP` moving at `v_AP` (in A); returns the status.
  SimStatus Step(const Vec3& p_AP, const Vec3& v_AP) {
    SimInputs in = Inputs(p_AP, v_AP);
    ++frame_;
    tip_A_ = p_AP;
    return sim_->Step(in);
  }

  /// One frame with a second receiver (kSecondReceiverId, the first receiver the nearest)
  /// whose tip is at `p2_AP` moving at `v2_AP`; returns the status.
  SimStatus Step(const Vec3& p_AP, const Vec3& v_AP, const Vec3& p2_AP, const Vec3& v2_AP) {
    SimInputs in = Inputs(p_AP, v_AP);
    in.other_receiver_count = 1;
    in.other_receivers[0].id = kSecondReceiverId;
    in.other_receivers[0].kinematics = Receiver(p2_AP, v2_AP, second_tip_R_);
    ++frame_;
    tip_A_ = p_AP;
    return sim_->Step(in);
  }

  /// The tip on the basket's trim axis at `behind_m` behind the current coupling point, `offset`
  /// across it (in D's y and z) [m].
  [[nodiscard]] Vec3 OnAxis(double behind_m, const Vec3& offset_D = Vec3::Zero()) const {
    return sim_->outputs().p_AD + R_AD0_ * (Vec3(-behind_m, 0.0, 0.0) + offset_D);
  }
  [[nodiscard]] Vec3 axis_A() const { return R_AD0_.col(0); }
  [[nodiscard]] const HoseSimulator& sim() const { return *sim_; }
  [[nodiscard]] const HoseSimParams& params() const { return params_; }
  [[nodiscard]] const Config& config() const { return config_; }
  [[nodiscard]] double dt() const { return sim_->dt(); }
  [[nodiscard]] const Vec3& tip_A() const { return tip_A_; }

  static constexpr std::uint32_t kReceiverId = 3;
  static constexpr std::uint32_t kSecondReceiverId = 5;

 private:
  /// The probe tip in R of receiver `id`'s type (receiver.other_types) [m].
  [[nodiscard]] Vec3 TipOf(std::uint32_t id) const {
    const int type = ProbeTypeOf(params_.docking, id);
    return params_.docking.contact.probe_types[static_cast<std::size_t>(type)].tip_R;
  }

  /// The receiver, flying with the tanker, whose tip `tip_R` (in R) is at `p_AP` moving at
  /// `v_AP` (in A) at the current frame's start.
  [[nodiscard]] AircraftKinematics Receiver(const Vec3& p_AP, const Vec3& v_AP,
                                            const Vec3& tip_R) const {
    const double t = static_cast<double>(frame_) * sim_->dt();
    AircraftKinematics r = base_.tanker;
    const Vec3 p_WH = frame0_.p_WH + frame0_.v_WH * t;
    r.p_WB = p_WH + frame0_.R_WA * p_AP - base_.tanker.q_WB * tip_R;
    r.v_WB = frame0_.v_WH + frame0_.R_WA * v_AP;
    return r;
  }

  /// The inputs of the current frame with the first receiver's tip at `p_AP`, `v_AP`.
  [[nodiscard]] SimInputs Inputs(const Vec3& p_AP, const Vec3& v_AP) const {
    const double t = static_cast<double>(frame_) * sim_->dt();
    SimInputs in = base_;
    in.tanker.p_WB = base_.tanker.p_WB + base_.tanker.v_WB * t;
    in.receiver_present = true;
    in.receiver_id = kReceiverId;
    in.receiver = Receiver(p_AP, v_AP, tip_R_);
    return in;
  }

  Config config_;
  HoseSimParams params_;
  std::unique_ptr<HoseSimulator> sim_;
  SimInputs base_;
  HoseFrame frame0_;
  Vec3 tip_R_ = Vec3::Zero();         // the first receiver's probe tip in R [m]
  Vec3 second_tip_R_ = Vec3::Zero();  // the second's [m]
  Mat3 R_AD0_ = Mat3::Identity();
  Vec3 tip_A_ = Vec3::Zero();
  std::int64_t frame_ = 0;
};

/// The events of one kind seen over a run.
struct EventLog {
  std::vector<DockingEvent> events;
  std::vector<std::int64_t> frames;
  void Take(const SimOutputs& o, std::int64_t frame) {
    for (int i = 0; i < o.coupling_events.count; ++i) {
      events.push_back(o.coupling_events.events[static_cast<std::size_t>(i)]);
      frames.push_back(frame);
    }
  }
  [[nodiscard]] int Count(DockingEventKind kind) const {
    int c = 0;
    for (const DockingEvent& e : events) c += e.kind == kind ? 1 : 0;
    return c;
  }
  [[nodiscard]] const DockingEvent* First(DockingEventKind kind) const {
    for (const DockingEvent& e : events) {
      if (e.kind == kind) return &e;
    }
    return nullptr;
  }
};

/// Flies an approach along the axis at `closure_mps` from `start_m` behind the coupling point,
/// the pilot correcting onto the basket until `lock_m` behind it; stops at the capture or after
/// `max_s`. Returns the frame of the capture (-1: none).
inline std::int64_t Approach(DockingRun& run, EventLog& log, double closure_mps,
                             const Vec3& offset_D, double start_m = 1.5, double lock_m = 1.0,
                             double max_s = 3.0) {
  double behind = start_m;
  Vec3 tip = run.OnAxis(behind, offset_D);
  const Vec3 v = closure_mps * run.axis_A();
  for (std::int64_t k = 0; k < std::lround(max_s / run.dt()); ++k) {
    if (behind > lock_m) tip = run.OnAxis(behind, offset_D);
    EXPECT_EQ(run.Step(tip, v), SimStatus::kOk) << k;
    log.Take(run.sim().outputs(), k);
    if (run.sim().outputs().coupling == CouplingState::kCoupled) return k;
    tip += v * run.dt();
    behind -= closure_mps * run.dt();
  }
  return -1;
}

/// What two receivers at the basket at once did.
struct TwoReceiverRun {
  EventLog log;                     ///< every event of the run
  std::uint32_t coupled_id = 0;     ///< the latched receiver at the end
  std::uint64_t captures = 0;       ///< captures counted at the end
  std::int64_t first_capture = -1;  ///< frame of the first capture (-1: none)
};

/// Two receivers fly the same centred approach along the axis at `closure_mps` [m/s], the second
/// `lag_m` [m] behind the first and `offset_D` off the axis (in D's y and z), both corrected onto
/// the basket until the first is `lock_m` behind it; the first stops at its capture (holding
/// there), the second flies on until its tip centre is `past_m` [m] past the coupling point
/// along the basket axis at a frame's end (so it crosses the latch plane at the full closure;
/// a kinematic tip's overshoot of up to one frame's travel presses the seat, so the rate should
/// be high) and then backs out at the same speed (so that its contact episode ends and is
/// reported), for `back_s` [s]. The probes do not touch each other
/// (the contact model has no probe-probe contact), so the second reaches the throat and seat of
/// a basket the first holds: the hardest case for "the first capture wins".
inline TwoReceiverRun TwoAtTheBasket(DockingRun& run, double closure_mps, double lag_m,
                                     const Vec3& offset_D, double past_m, double back_s = 1.5,
                                     double start_m = 1.5, double lock_m = 1.0) {
  TwoReceiverRun out;
  double behind = start_m;
  Vec3 tip = run.OnAxis(behind);
  Vec3 tip2 = run.OnAxis(behind + lag_m, offset_D);
  const Vec3 v = closure_mps * run.axis_A();
  const std::int64_t max_frames = std::lround((start_m + lag_m) / closure_mps / run.dt()) * 2;
  const std::int64_t back_frames = std::lround(back_s / run.dt());
  std::int64_t backing = -1;  // frames backed out so far (-1: still closing)
  for (std::int64_t k = 0; k < max_frames + back_frames && backing < back_frames; ++k) {
    const bool first_moves = out.first_capture < 0;
    if (behind > lock_m) {
      tip = run.OnAxis(behind);
      tip2 = run.OnAxis(behind + lag_m, offset_D);
    }
    const Vec3 v2 = backing >= 0 ? Vec3(-v) : v;
    EXPECT_EQ(run.Step(tip, first_moves ? v : Vec3::Zero(), tip2, v2), SimStatus::kOk) << k;
    const SimOutputs& o = run.sim().outputs();
    out.log.Take(o, k);
    if (first_moves && o.coupling == CouplingState::kCoupled) out.first_capture = k;
    if (first_moves) tip += v * run.dt();
    tip2 += v2 * run.dt();
    behind -= closure_mps * run.dt();
    if (backing >= 0) {
      ++backing;
    } else if ((tip2 - o.p_AD).dot(run.axis_A()) >= past_m) {
      backing = 0;
    }
  }
  EXPECT_GE(backing, back_frames) << "the second receiver never reached the seat";
  out.coupled_id = run.sim().outputs().coupled_receiver_id;
  out.captures = run.sim().outputs().docking.captures;
  return out;
}

/// The overrides under which a simulator's steady state is the one `aar_sim steady` solves: the
/// tanker's wake and slipstream off (the steady command solves in the free stream alone).
inline std::vector<std::string> FreeStreamOverrides(std::vector<std::string> overrides = {}) {
  overrides.emplace_back("flow.tanker_wake.enabled=false");
  overrides.emplace_back("flow.slipstream.enabled=false");
  return overrides;
}

/// A coupled simulator held still at one probe position, against the held-end steady state
/// there (what `aar_sim steady --hold` solves).
struct CoupledEquilibrium {
  Vec3 hold_A = Vec3::Zero();    ///< the hold point (tip centre, centred) [m]
  Vec3 p_AD = Vec3::Zero();      ///< the simulator's settled coupling point [m]
  double tension_root_N = 0.0;   ///< its settled root tension [N]
  double drift_m = 0.0;          ///< the coupling point's travel over the last second [m]
  double tension_swing_N = 0.0;  ///< the root tension's range over the last second [N]
  double length_m = 0.0;         ///< the hose length it settled at (the reel's) [m]
  SteadyStateResult held;        ///< the held-end steady state at hold_A
  [[nodiscard]] double position_error_m() const { return (p_AD - held.p_drogue_A).norm(); }
  [[nodiscard]] double tension_error() const {
    return std::abs(tension_root_N - held.tension_root) / held.tension_root;
  }
};

/// Moves the latched probe from where it is to `target_A` along a cosine ramp over `move_s`, holds
/// it there for `hold_s` and solves the held-end steady state at the hold point (the tip centre:
/// the latch has centred the capture offset by then) for the hose length the simulator ends
/// with (a reel's; the configured one while it stays on its stop).
inline CoupledEquilibrium SettleCoupled(DockingRun& run, const Vec3& target_A, double move_s,
                                        double hold_s) {
  const Vec3 start = run.tip_A();
  const std::int64_t moving = std::lround(move_s / run.dt());
  const std::int64_t holding = std::lround(hold_s / run.dt());
  const std::int64_t last_second = std::lround(1.0 / run.dt());
  CoupledEquilibrium e;
  Vec3 x0_window = Vec3::Zero();
  double t_min = 0.0, t_max = 0.0;
  for (std::int64_t k = 0; k < moving + holding; ++k) {
    Vec3 tip = target_A;
    Vec3 v = Vec3::Zero();
    if (k < moving) {
      const double phase =
          std::numbers::pi * static_cast<double>(k + 1) / static_cast<double>(moving);
      tip = start + (target_A - start) * 0.5 * (1.0 - std::cos(phase));
      v = (target_A - start) * 0.5 * std::numbers::pi / move_s * std::sin(phase);
    }
    EXPECT_EQ(run.Step(tip, v), SimStatus::kOk) << k;
    const SimOutputs& o = run.sim().outputs();
    EXPECT_EQ(o.coupling, CouplingState::kCoupled) << k;
    if (k == moving + holding - last_second) {
      x0_window = o.p_AD;
      t_min = t_max = o.tension_root_N;
    } else if (k > moving + holding - last_second) {
      e.drift_m = std::max(e.drift_m, (o.p_AD - x0_window).norm());
      t_min = std::min(t_min, o.tension_root_N);
      t_max = std::max(t_max, o.tension_root_N);
    }
  }
  const SimOutputs& o = run.sim().outputs();
  e.hold_A = target_A;
  e.p_AD = o.p_AD;
  e.tension_root_N = o.tension_root_N;
  e.tension_swing_N = t_max - t_min;
  e.length_m = o.hose_length_m;
  SteadyStateParams held = SteadyStateParamsFromConfig(run.config());
  held.length = o.hose_length_m;
  e.held = SolveHeldSteadyState(held, target_A);
  return e;
}

/// One probe position of the coupled-equilibrium checks.
struct EquilibriumProbe {
  const char* name = "";            ///< for the trace and the printout
  Vec3 at_A = Vec3::Zero();         ///< the probe position [m]
  bool held_to_acceptance = false;  ///< false: measured only (docs/validation.md: not met there)
};

/// The probe positions of the coupled-equilibrium checks around `capture_A`, the tip where a
/// capture left it on `run`: there, 0.1 m to the right of the basket axis, and 0.1 m up (which
/// moves the hose's end 3 cm along its tangent towards the root, 0.1 m sin 18 deg: a push-in,
/// measured only).
inline std::array<EquilibriumProbe, 3> EquilibriumProbes(const DockingRun& run,
                                                         const Vec3& capture_A) {
  const Vec3 across = run.axis_A().cross(Vec3::UnitZ()).normalized();
  const Vec3 up = run.axis_A().cross(across).normalized();
  return {EquilibriumProbe{"capture", capture_A, true},
          EquilibriumProbe{"0.1 m right", capture_A + 0.1 * across, true},
          EquilibriumProbe{"0.1 m up", capture_A + 0.1 * up, false}};
}

/// Prints one coupled equilibrium of `model` (its name) at `probe`.
inline void PrintEquilibrium(const char* model, const EquilibriumProbe& probe,
                             const CoupledEquilibrium& e) {
  std::printf(
      "%s coupled at %s: coupling point %.3f mm from the held end (probe force %.0f N), root "
      "tension %.1f N against %.1f N held (%.2f %%); last second drift %.3f mm, tension swing "
      "%.2f N; hose length %.4f m\n",
      model, probe.name, e.position_error_m() * 1e3, e.held.probe_force_A.norm(), e.tension_root_N,
      e.held.tension_root, e.tension_error() * 1e2, e.drift_m * 1e3, e.tension_swing_N, e.length_m);
}

/// Closure speed of the captures the push-in runs start from [m/s].
inline constexpr double kPushInCapture_mps = 1.5;

/// A receiver's push-in after a centred capture at kPushInCapture_mps: the probe goes on along
/// the basket axis without stopping, its speed eased by cosine ramps of `ramp_s` from the capture's
/// to `speed` [m/s] and, `distance` [m] after the capture, back to rest, then holds for `hold_s`
/// (a receiver of some tonnes changes its closure speed over a second or so: the ramps' peak
/// deceleration pi speed / (2 ramp_s) is 0.24 g at 1.5 m/s over 1 s). Per frame: the root
/// tension, the reel's length, the coupling point's step against the probe's and the node count.
struct PushInRun {
  std::vector<double> tension_N, least_N, length_m, time_s;
  std::vector<int> segments;
  std::vector<double> step_excess_m;   // per frame |step x0| - |step probe| [m]
  double worst_merge_excess_m = -1.0;  // its largest over the frames that changed the node count
  double peak_N = 0.0;                 // coupled_peak_tension_N at the end [N]
  double hold_start_s = 0.0;           // the end of the push-in [s]
  EventLog log;
  bool coupled = true;  // coupled all along
};

/// The probe's speed [m/s] along the axis at `t` [s] after the capture, and whether it still moves:
/// a cosine ramp from `v0` to `v1` over `ramp_s`, `v1` until the last ramp, which brings it to rest
/// `distance` [m] after the capture.
struct PushProfile {
  double v0, v1, distance, ramp_s;
  [[nodiscard]] double cruise_end_s() const {
    // the ramps cover (v0 + v1) ramp / 2 and v1 ramp / 2
    const double ramps_m = 0.5 * (v0 + v1) * ramp_s + 0.5 * v1 * ramp_s;
    return ramp_s + std::max(0.0, distance - ramps_m) / v1;
  }
  [[nodiscard]] double end_s() const { return cruise_end_s() + ramp_s; }
  [[nodiscard]] double SpeedAt(double t) const {
    const double pi = std::numbers::pi;
    if (t < ramp_s) return v0 + (v1 - v0) * 0.5 * (1.0 - std::cos(pi * t / ramp_s));
    if (t < cruise_end_s()) return v1;
    if (t < end_s()) return v1 * 0.5 * (1.0 + std::cos(pi * (t - cruise_end_s()) / ramp_s));
    return 0.0;
  }
};

/// The push-in of PushProfile on `run` (`speed` [m/s], `distance` [m], then `hold_s` [s]) after a
/// centred capture at kPushInCapture_mps; `segments` gives the model's node count (a reference's;
/// empty: 0).
inline PushInRun RunPushIn(DockingRun& run, double speed, double distance, double hold_s,
                           double ramp_s = 1.0, const std::function<int()>& segments_of = {}) {
  PushInRun r;
  EXPECT_GE(Approach(run, r.log, kPushInCapture_mps, Vec3::Zero()), 0);
  const auto count = [&segments_of] { return segments_of ? segments_of() : 0; };
  const double dt = run.dt();
  const PushProfile profile{kPushInCapture_mps, speed, distance, ramp_s};
  const std::int64_t pushing = std::lround(profile.end_s() / dt);
  const std::int64_t frames = pushing + std::lround(hold_s / dt);
  Vec3 tip = run.tip_A() + kPushInCapture_mps * run.axis_A() * dt;  // where the capture left it
  Vec3 x0 = run.sim().outputs().p_AD;
  int segments = count();
  for (std::int64_t k = 0; k < frames; ++k) {
    // the speed at the frame's end, the position by the trapezoid over the frame
    const double t0 = static_cast<double>(k) * dt;
    const double u = profile.SpeedAt(t0 + dt);
    const Vec3 next = tip + 0.5 * (profile.SpeedAt(t0) + u) * dt * run.axis_A();
    EXPECT_EQ(run.Step(next, u * run.axis_A()), SimStatus::kOk) << k;
    const SimOutputs& o = run.sim().outputs();
    r.log.Take(o, k);
    r.coupled = r.coupled && o.coupling == CouplingState::kCoupled;
    const double excess = (o.p_AD - x0).norm() - (next - tip).norm();
    r.step_excess_m.push_back(excess);
    if (count() != segments) {
      r.worst_merge_excess_m = std::max(r.worst_merge_excess_m, excess);
    }
    segments = count();
    r.tension_N.push_back(o.tension_root_N);
    r.least_N.push_back(o.least_tension_N);
    r.length_m.push_back(o.hose_length_m);
    r.time_s.push_back(o.sim_time_s);
    r.segments.push_back(segments);
    r.peak_N = o.coupled_peak_tension_N;
    if (k == pushing - 1) r.hold_start_s = o.sim_time_s;
    if (!r.coupled) break;  // released: this frame is the last
    tip = next;
    x0 = o.p_AD;
  }
  return r;
}

/// The largest of `values` [-] over the frames of `r` from `from_s` [s] on (-inf: none).
inline double LargestFrom(const PushInRun& r, const std::vector<double>& values, double from_s) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (r.time_s[k] >= from_s) worst = std::max(worst, values[k]);
  }
  return worst;
}

/// The largest |T_root - T_set| / T_set [-] over the frames of `r` from `from_s` [s] on, for the
/// reel's set tension `set_tension_N` [N].
inline double LargestTensionErrorFrom(const PushInRun& r, double set_tension_N, double from_s) {
  std::vector<double> error(r.tension_N.size());
  for (std::size_t k = 0; k < error.size(); ++k) {
    error[k] = std::abs(r.tension_N[k] - set_tension_N) / set_tension_N;
  }
  return LargestFrom(r, error, from_s);
}

}  // namespace aar::test
