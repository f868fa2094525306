#include "core/sim/scenario_run.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/config/model_params.hpp"
#include "core/config/scenario_file.hpp"
#include "core/config/trajectory_file.hpp"
#include "core/sim/modal_simulator.hpp"
#include "tests/support/test_config.hpp"

namespace aar {
namespace {

/// A simulator that records what it was given and rejects every `reject_every`-th step.
class RecordingSimulator final : public HoseSimulator {
 public:
  explicit RecordingSimulator(double dt, int reject_every) : dt_(dt), reject_every_(reject_every) {}
  SimStatus Step(const SimInputs& inputs) noexcept override {
    inputs_.push_back(inputs);
    outputs_.frame = inputs_.size();
    return reject_every_ > 0 && inputs_.size() % static_cast<std::size_t>(reject_every_) == 0
               ? SimStatus::kBadInput
               : SimStatus::kOk;
  }
  const SimOutputs& outputs() const noexcept override { return outputs_; }
  double dt() const noexcept override { return dt_; }
  void Reset() override { inputs_.clear(); }
  void ShapeA(int, Vec3*) const override {}
  const char* name() const noexcept override { return "recording"; }
  const std::vector<SimInputs>& inputs() const { return inputs_; }

 private:
  double dt_;
  int reject_every_;
  std::vector<SimInputs> inputs_;
  SimOutputs outputs_;
};

TEST(ScenarioRun, FramesAreTheRoundedDurationOverTheStep) {
  Scenario s;
  s.duration_s = 10.0;
  EXPECT_EQ(ScenarioFrames(s, 0.01), 1000);
  EXPECT_EQ(ScenarioFrames(s, 0.003), 3333);  // 3333.3 rounds down
  s.duration_s = 0.025;
  EXPECT_EQ(ScenarioFrames(s, 0.01), 3);  // 2.5 rounds away from zero
  EXPECT_EQ(ScenarioFrames(s, 0.0), 0);   // no step, no frames
}

TEST(ScenarioRun, FrameKGetsTheScenariosInputsAtKTimesTheStepAndRejectionsAreCounted) {
  const Config config = test::TestConfig();
  const Scenario scenario = LoadScenario(test::ScenarioPath("approach"));
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  constexpr double kDt_s = 0.02;
  constexpr int kRejectEvery = 7;
  RecordingSimulator sim(kDt_s, kRejectEvery);
  std::int64_t calls = 0;
  const ScenarioRunSummary summary = RunScenario(
      sim, scenario, geometry, [&](std::int64_t k, const SimInputs&, const SimOutputs& o) {
        EXPECT_EQ(k, calls);
        EXPECT_EQ(o.frame, static_cast<std::uint64_t>(k + 1));  // called after the step
        ++calls;
      });
  const std::int64_t frames = ScenarioFrames(scenario, kDt_s);
  EXPECT_EQ(summary.frames, frames);
  EXPECT_EQ(calls, frames);
  EXPECT_EQ(summary.rejected, frames / kRejectEvery);
  ASSERT_EQ(static_cast<std::int64_t>(sim.inputs().size()), frames);
  for (std::int64_t k : {std::int64_t{0}, frames / 2, frames - 1}) {
    const SimInputs expected = ScenarioInputsAt(scenario, geometry, static_cast<double>(k) * kDt_s);
    const SimInputs& got = sim.inputs()[static_cast<std::size_t>(k)];
    EXPECT_EQ(got.tanker.p_WB, expected.tanker.p_WB) << k;
    EXPECT_EQ(got.tanker.v_WB, expected.tanker.v_WB) << k;
    EXPECT_EQ(got.receiver_present, expected.receiver_present) << k;
    EXPECT_EQ(got.receiver.p_WB, expected.receiver.p_WB) << k;
  }
}

TEST(ScenarioRun, AHeaveRecordedAsATrajectoryFliesTheBasketAsTheHeaveItself) {
  // the `heave` segment (0.25 m at 1 Hz, 3 cycles between two straight seconds) and the same
  // motion written at 100 Hz as a trajectory file (core/config/trajectory_file.hpp), each
  // through the modal simulator: the basket's paths in W agree within the spline's error
  const std::filesystem::path dir =
      std::filesystem::path(AAR_BINARY_DIR) / "scenario_run_test" / "trajectory";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Scenario analytic = LoadScenarioFromString(
      "duration_s: 5\ntanker: {heading_deg: 30, true_airspeed_mps: 110, alpha_deg: 3, segments: "
      "[{kind: straight, duration_s: 1}, {kind: heave, duration_s: 3, amplitude_m: 0.25, "
      "frequency_hz: 1, cycles: 3}]}\n",
      "heave.yaml");
  const Config config = test::TestConfig();
  const ScenarioGeometry geometry = ScenarioGeometryFromConfig(config);
  constexpr double kH = 0.01;  // sample step of the recording [s]
  {
    std::ofstream csv(dir / "heave.csv");
    WriteTrajectoryHeader(csv);
    for (int k = 0; k <= 500; ++k) {
      const AircraftKinematics tk = ScenarioInputsAt(analytic, geometry, k * kH).tanker;
      WriteTrajectoryRow(csv, k * kH, tk.p_WB, tk.q_WB);
    }
  }
  std::ofstream(dir / "heave.yaml") << "tanker: {trajectory_file: heave.csv}\n";
  const Scenario recorded = LoadScenario(dir / "heave.yaml");
  ASSERT_EQ(ScenarioFrames(recorded, 0.01), ScenarioFrames(analytic, 0.01));

  const HoseSimParams params = HoseSimParamsFromConfig(config);
  double dt = 0.0;  // the simulator's step [s]
  auto basket_path = [&](const Scenario& scenario) {
    ModalSimulator sim(params);
    dt = sim.dt();
    std::vector<Vec3> path;
    const ScenarioRunSummary summary = RunScenario(
        sim, scenario, geometry,
        [&](std::int64_t, const SimInputs&, const SimOutputs& o) { path.push_back(o.p_WD); });
    EXPECT_EQ(summary.rejected, 0);
    return path;
  };
  const std::vector<Vec3> a = basket_path(analytic);
  const std::vector<Vec3> b = basket_path(recorded);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  // the basket's excursion from its straight-flight path (the first frame's position carried at
  // the tanker's velocity): its largest value E sets the scale
  const Vec3 v0 = ScenarioInputsAt(analytic, geometry, 0.0).tanker.v_WB;
  double excursion = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec3 trim = a.front() + v0 * (static_cast<double>(k) * dt);
    excursion = std::max(excursion, (a[k] - trim).norm());
    worst = std::max(worst, (b[k] - a[k]).norm());
  }
  // the modal model is linear in the exit's rate and acceleration (docs/validation.md, transfer
  // functions) and places the basket from the exit. The recorded run's inputs differ from the
  // heave's by at most r of their peaks: r = the Hall-Meyer acceleration bound over the peak
  // heave acceleration A w^2, with M4 = 3.03 A w^4 (tanker_trajectory_test), r = 3/8 h^2 3.03 w^2
  // = 4.5e-3 (the rate's share, 1/24 h^3 3.03 w^3, is 100 times smaller). The error's leading
  // term, h^2/12 times the fourth derivative, has the heave's own shape (w^4 times the motion for
  // a sinusoid), so its response is at most r E; the ripple at the 100 Hz sample rate, far above
  // the hose's modes, adds at most as much again: tol = 2 r E, plus the position bound 1.6e-7 m
  const double w = 2.0 * std::numbers::pi;
  const double r = kSplineAccelerationErrorFactor * kH * kH * 3.03 * w * w;
  const double tol = 2.0 * r * excursion + 1.6e-7;
  EXPECT_GT(excursion, 0.05);  // the heave moves the basket
  EXPECT_LE(worst, tol);
  std::printf(
      "[measured] basket excursion %.4f m, recorded vs analytic heave: largest "
      "difference %.3g m, tolerance %.3g m\n",
      excursion, worst, tol);
}

}  // namespace
}  // namespace aar
