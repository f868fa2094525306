#pragma once
/// \file
/// Test support for docking: a receiver's probe flown in the hose frame A against the basket of a
/// modal or reference simulator in steady straight flight, and a log of the docking events.

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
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
    tip_R_ = params_.docking.contact.probe_types[0].tip_R;
    const SimOutputs& o = sim_->outputs();
    R_AD0_ = frame0_.R_WA.transpose() * o.q_WD.toRotationMatrix();
  }

  /// One frame with the tip at `p_AP` moving at `v_AP` (in A); returns the status.
  SimStatus Step(const Vec3& p_AP, const Vec3& v_AP) {
    const double t = static_cast<double>(frame_) * sim_->dt();
    SimInputs in = base_;
    in.tanker.p_WB = base_.tanker.p_WB + base_.tanker.v_WB * t;
    in.receiver_present = true;
    in.receiver_id = kReceiverId;
    in.receiver = base_.tanker;
    const Vec3 p_WH = frame0_.p_WH + frame0_.v_WH * t;
    in.receiver.p_WB = p_WH + frame0_.R_WA * p_AP - base_.tanker.q_WB * tip_R_;
    in.receiver.v_WB = frame0_.v_WH + frame0_.R_WA * v_AP;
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

 private:
  Config config_;
  HoseSimParams params_;
  std::unique_ptr<HoseSimulator> sim_;
  SimInputs base_;
  HoseFrame frame0_;
  Vec3 tip_R_ = Vec3::Zero();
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

}  // namespace aar::test
